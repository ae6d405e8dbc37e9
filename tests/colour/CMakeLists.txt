# Interference colour (src/io/interference_colour.*) and the Python colour tools (tools/).
tfsph_unit_test(test_colour SOURCES test_interference_colour.cpp DEPENDS tfsph_io)

# CSV of the C++ colours, for comparing the numpy pipeline that makes the ParaView preset.
add_executable(colour_dump colour_dump.cpp)
target_link_libraries(colour_dump PRIVATE tfsph_io)

set(TFSPH_PYTHON /usr/bin/python3)  # Debian's, with numpy, h5py and matplotlib
add_test(NAME colour_tools_py
  COMMAND ${TFSPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_colour_tools.py $<TARGET_FILE:colour_dump>)
add_test(NAME render_py COMMAND ${TFSPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_render.py)
set_tests_properties(colour_tools_py render_py PROPERTIES TIMEOUT 120 ENVIRONMENT "MPLBACKEND=Agg")
