# DroNet as an application: metrics, dataset walking, command rule, acquisition timing,
# SPI messages, CSV/progress output (unit, in memory); eval/stream through the CLI on a
# synthetic DroNet and, when ../shared is there, on the HiMax frames (skipped otherwise).
set(AT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)

add_executable(test_app
  metrics_test.cc
  dataset_test.cc
  control_test.cc
  acquisition_test.cc
  output_test.cc
  cli_app_test.cc
  camera_app_test.cc
  app_devices_test.cc
  session_test.cc)
target_link_libraries(test_app PRIVATE at_app at_cli at_test_cli at_front at_ref at_flow GTest::gtest_main)

# The camera / SPI device program (tests/guest/app/devices.c), natively; its GAP8 ELF comes
# from the guest build and runs on gap8-emu when both exist (the tests skip otherwise).
add_executable(app_host_devices ${CMAKE_SOURCE_DIR}/tests/guest/app/devices.c)
target_link_libraries(app_host_devices PRIVATE rt_host)
at_warnings(app_host_devices)
add_dependencies(test_app app_host_devices)
set(_emu "")
if(TARGET gap8-emu)
  set(_emu $<TARGET_FILE:gap8-emu>)
  add_dependencies(test_app gap8-emu)
endif()
set(_guest "")
if(GAP8_GUEST_ENABLED)
  set(_guest ${GAP8_GUEST_DIR}/tests/guest/app)
  add_dependencies(test_app gap8_guest)
endif()
target_compile_definitions(test_app PRIVATE
  AT_GRAPHS_DIR="${CMAKE_SOURCE_DIR}/graphs"
  AT_APP_GRAPHS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/graphs"
  AT_SHARED_DIR="${AT_SHARED_DIR}"
  AT_GAP8_EMU="${_emu}"
  AT_GUEST_APP_DIR="${_guest}"
  AT_NATIVE_DEVICES="$<TARGET_FILE:app_host_devices>")
at_warnings(test_app)
# DroNet on the HiMax frames through the generated code (host: all 34 frames, emu: two)
# takes tens of seconds: release configuration only.
gtest_discover_tests(test_app TEST_FILTER "-CameraApp.HimaxDev*")
add_test(NAME app.himax.host COMMAND test_app --gtest_filter=CameraApp.HimaxDevHost*)
add_test(NAME app.himax.emu COMMAND test_app --gtest_filter=CameraApp.HimaxDevEmulator*)
set_tests_properties(app.himax.host app.himax.emu PROPERTIES LABELS slow)
