#pragma once

namespace hpomdp {

/// The version of hpomdp (the CMake project's version, e.g. "0.1.0").
const char* Version();

}  // namespace hpomdp
