fracas_add_test(NAME test_output
  SOURCES OutputFixture.cpp PlainHdf5.cpp ResultsWriterTest.cpp CheckpointTest.cpp RunDirectoryTest.cpp
          ${PROJECT_SOURCE_DIR}/tests/common/TestMain.cpp
  LABELS unit output RANKS 1 2)
# The tests read the files back with the plain HDF5 C API.
target_link_libraries(test_output PRIVATE HDF5OpenMPI::HDF5)
