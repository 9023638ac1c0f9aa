fracas_add_test(NAME test_triangle_search SOURCES test_triangle_search.cpp
                ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp LABELS unit contact)
