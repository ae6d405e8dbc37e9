# tfsph_library(<name> SOURCES ... DEPENDS ...): one static library per folder of src/.
# A folder without sources yet (headers only) becomes an interface library.
function(tfsph_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_SOURCES)
    add_library(tfsph_${name} STATIC ${ARG_SOURCES})
    target_include_directories(tfsph_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(tfsph_${name} PUBLIC ${ARG_DEPENDS})
  else()
    add_library(tfsph_${name} INTERFACE)
    target_include_directories(tfsph_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(tfsph_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()
