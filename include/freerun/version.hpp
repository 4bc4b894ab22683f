#pragma once
// The version string stamped into every result: "<project version>+<git describe>".
namespace freerun {
const char* version();
}
