#pragma once

// Arm semihosting (BKPT 0xAB on M-profile): the image's console and exit code, carried by the
// debugger or, here, by QEMU's -semihosting. Nothing else in the images talks to the outside.

namespace birp::mcu {

// SYS_WRITE0: a NUL-terminated string to the host's console.
void write(const char* text);

// SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit: QEMU exits with `code`.
[[noreturn]] void exit(int code);

}  // namespace birp::mcu
