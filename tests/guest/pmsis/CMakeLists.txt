# Guest program of the PMSIS camera / SPI test (tests/runtime/pmsis_devices_test.cc, which
# also builds the same source natively against pmsis_host).
gap8_add_executable(pmsis_devices SOURCES devices.c LIBS pmsis_gap8)
