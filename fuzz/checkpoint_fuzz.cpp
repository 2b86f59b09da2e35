// The checkpoint reader (scenario/run_checkpoint.hpp on core/binary_archive.hpp). The first byte
// picks the form: even, the rest is a whole file (magic, version, kind, build fingerprint,
// length, checksum, payload); odd, the rest is a payload that this harness wraps in a valid header
// (this program's fingerprint, the right length and checksum), so that the fuzzer reaches the
// payload's reader instead of stopping at the checksum. Invariants: only CheckpointError escapes;
// a checkpoint read, written and read again writes the same bytes (the format is exact).
#include <string>

#include "core/binary_archive.hpp"
#include "core/durable_file.hpp"
#include "fuzz_check.hpp"
#include "scenario/run_checkpoint.hpp"
#include "targets.hpp"

namespace scree::fuzz {

namespace {
std::string with_header(std::string_view payload, std::uint32_t kind) {
  ArchiveWriter out;
  for (char ch : std::string_view("SCREECKP")) out.value(ch);
  out.value<std::uint32_t>(1);
  out.value(kind);
  out.value(build_fingerprint());
  out.value<std::uint64_t>(payload.size());
  out.value(fnv1a64(payload));
  return out.take() + std::string(payload);
}
}  // namespace

int checkpoint(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest = as_text(data + 1, size - 1);
  const std::string bytes = (data[0] & 1) ? with_header(rest, (data[0] & 2) ? 2 : 1) : std::string(rest);
  RunCheckpoint c;
  try {
    c = decode_checkpoint(bytes, "fuzz input");
  } catch (const CheckpointError&) {
    return 0;
  }
  const std::string once = encode_checkpoint(c);
  std::string twice;
  try {
    twice = encode_checkpoint(decode_checkpoint(once, "re-encoded checkpoint"));
  } catch (const CheckpointError& e) {
    check(false, std::string("a re-encoded checkpoint is refused: ") + e.what());
  }
  check(once == twice, "a checkpoint read back from its own bytes writes other bytes");
  return 0;
}

}  // namespace scree::fuzz
