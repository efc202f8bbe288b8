optiline_test(core_test LABELS unit SOURCES atomic_file_test.cpp embedded_test.cpp file_text_test.cpp
              json_reader_test.cpp local_projection_test.cpp text_test.cpp DEPS optiline_core)
optiline_test(doc_citation_test LABELS unit SOURCES doc_citation_test.cpp)
