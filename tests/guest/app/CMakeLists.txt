# Guest program of the camera / SPI device tests (tests/app/app_devices_test.cc, which also
# builds the same source natively against rt_host).
gap8_add_executable(app_devices SOURCES devices.c)
