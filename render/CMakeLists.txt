# 2-D plates (Cairo) and 3-D plates (OSMesa). Reads only src/model structs.
