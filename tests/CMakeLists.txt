# Test folders, one per component; each owns its CMakeLists.txt. The guest build (GAP8
# side) takes the programs under guest/; the host build takes the rest.
if(GAP8_TARGET)
  foreach(d isa runtime kernels autotiler app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guest/${d}/CMakeLists.txt)
      add_subdirectory(guest/${d})
    endif()
  endforeach()
  return()
endif()

include(GoogleTest)
foreach(d foundation emu runtime kernels autotiler memory explore app fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
