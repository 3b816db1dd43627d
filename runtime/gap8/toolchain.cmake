# CMake toolchain file for the GAP8 guest build: Debian's riscv64-unknown-elf-gcc with
# picolibc, RV32IMC + Zicsr (Xpulp instructions are emitted with .insn). Executables are
# made with gap8_add_executable() (runtime/gap8/Gap8Executable.cmake), which supplies the
# linker script and links picolibc's rv32im multilib.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)
set(CMAKE_C_COMPILER riscv64-unknown-elf-gcc)
set(CMAKE_CXX_COMPILER riscv64-unknown-elf-g++)
set(CMAKE_ASM_COMPILER riscv64-unknown-elf-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(GAP8_ARCH_FLAGS "-march=rv32imc_zicsr -mabi=ilp32")
set(CMAKE_C_FLAGS_INIT "${GAP8_ARCH_FLAGS} --specs=picolibc.specs -ffreestanding -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${GAP8_ARCH_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${GAP8_ARCH_FLAGS} --specs=picolibc.specs")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostartfiles -Wl,--gc-sections -Wl,--no-warn-rwx-segments -mno-relax")
