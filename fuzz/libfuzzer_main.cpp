// libFuzzer's entry point for one target: SCREE_FUZZ_TARGET names its function (targets.hpp).
#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scree::fuzz::SCREE_FUZZ_TARGET(data, size);
}
