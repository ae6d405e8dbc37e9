# Checkpoints, frame output and diagnostics CSV (src/io/ except the interference colour).
# Scratch files go under the build tree, one directory per rank count so np1/np2/np3 can run
# at the same time.
set(TFSPH_IO_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/scratch)
tfsph_mpi_test(test_io
  SOURCES test_checkpoint.cpp test_frame_writer.cpp test_diagnostics_csv.cpp test_hdf5_util.cpp
  DEPENDS tfsph_io HDF5::HDF5
  TIMEOUT 120)
target_compile_definitions(test_io PRIVATE TFSPH_IO_TEST_DIR="${TFSPH_IO_TEST_DIR}")

# The frame series written by FrameWriter.SeriesForPythonCheck at 2 ranks, checked with h5py and
# xml.etree the way ParaView's XDMF reader would resolve it.
set_tests_properties(test_io.np2 PROPERTIES FIXTURES_SETUP io_frame_series)
add_test(NAME io_check_frame_py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_frame.py ${TFSPH_IO_TEST_DIR}/np2/python_series --expect film=3,bulk=2)
set_tests_properties(io_check_frame_py PROPERTIES FIXTURES_REQUIRED io_frame_series TIMEOUT 60)
