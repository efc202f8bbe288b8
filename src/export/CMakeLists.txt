# Writers of a score's track and solution for other programs: GeoJSON, KML and GPX. They read
# only model::XcScore; xc is linked for fix_time_utc (the IGC date + seconds as an ISO time).
optiline_module(export DEPS optiline_core optiline_model optiline_xc)
