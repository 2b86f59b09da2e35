#pragma once
// The fuzz targets' entry functions, LLVMFuzzerTestOneInput-style: each takes one input, returns
// 0, and aborts (fuzz_check.hpp) when it finds a broken invariant; an exception that escapes is a
// finding too. libfuzzer_main.cpp makes each one a libFuzzer program (SCREE_FUZZ, clang); the
// seed-replay test (tests/fuzz) calls them on the committed corpora with any compiler.
#include <cstddef>
#include <cstdint>

namespace scree::fuzz {

int job_spec(const std::uint8_t* data, std::size_t size);             // job_spec_fuzz.cpp
int experiment(const std::uint8_t* data, std::size_t size);           // experiment_fuzz.cpp
int calibration_request(const std::uint8_t* data, std::size_t size);  // calibration_request_fuzz.cpp
int url_router(const std::uint8_t* data, std::size_t size);           // url_router_fuzz.cpp
int checkpoint(const std::uint8_t* data, std::size_t size);           // checkpoint_fuzz.cpp
int utf8(const std::uint8_t* data, std::size_t size);                 // utf8_fuzz.cpp
int http(const std::uint8_t* data, std::size_t size);                 // http_fuzz.cpp

}  // namespace scree::fuzz
