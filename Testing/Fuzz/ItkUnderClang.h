// SPDX-License-Identifier: AGPL-3.0-or-later
// Debian's ITK 5.2 generated itk_compiler_detection.h for GCC alone: under clang it stops at "#error
// Unsupported compiler", which is why the fuzz build had left the labelmap reader out. Forced first into
// the fuzz build's ITK sources (-include), this includes the real header once, on its GCC branch with a GCC
// as recent as the C++17 features clang 14 has; its include guard then keeps ITK's own include a no-op,
// and clang's own macros come back after.
#pragma push_macro("__clang__")
#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#undef __clang__
#undef __GNUC__
#undef __GNUC_MINOR__
#define __GNUC__ 12
#define __GNUC_MINOR__ 2
#include <itk_compiler_detection.h>
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")
#pragma pop_macro("__clang__")
