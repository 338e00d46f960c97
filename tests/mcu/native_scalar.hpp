#pragma once

namespace birp::mcu {

// The scalar a core computes in natively: double with a double-precision FPU (Cortex-M7's
// FPv5-D16, every A-profile core), float with a single-precision one (Cortex-M4F's FPv4-SP).
#if defined(__ARM_FP) && (__ARM_FP & 0x8) == 0
using NativeScalar = float;
#else
using NativeScalar = double;
#endif

}  // namespace birp::mcu
