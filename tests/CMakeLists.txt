# Test folders, one per component; each owns its CMakeLists.txt. The guest build (GAP8
# side) takes the programs under guest/; the host build takes the rest.
if(GAP8_TARGET)
  foreach(d isa runtime kernels autotiler app pmsis)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guest/${d}/CMakeLists.txt)
      add_subdirectory(guest/${d})
    endif()
  endforeach()
  return()
endif()

include(GoogleTest)

# A test that compiles generated C and runs it on the host and on gap8-emu needs the host
# runtime and kernels, the emulator and the guest build before it runs.
function(at_test_runs_the_flow target)
  add_dependencies(${target} rt_host bk_host)
  if(TARGET gap8-emu)
    add_dependencies(${target} gap8-emu)
  endif()
  if(GAP8_GUEST_ENABLED)
    add_dependencies(${target} gap8_guest)
  endif()
endfunction()

# The autotiler command run in memory, for the tests that drive it (common/cli_capture.h).
add_library(at_test_cli INTERFACE)
target_include_directories(at_test_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(at_test_cli INTERFACE at_cli)

foreach(d foundation ir emu runtime kernels autotiler quant memory explore app onnx cli fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
