#include "core/command_args.hpp"

#include <gtest/gtest.h>

namespace scree {
namespace {

const ArgSpec kSpec{{"out", "experiment"}, {"progress"}};

std::string error_of(const std::vector<std::string>& words) {
  try {
    CommandArgs a(words, kSpec);
  } catch (const CommandArgsError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandArgs, ValuesFlagsAndPositionalsInAnyOrder) {
  const CommandArgs a({"job.json", "--out", "r.json", "--progress", "--experiment=a.json", "--experiment", "b.json"},
                      kSpec);
  EXPECT_EQ(a.positionals(), std::vector<std::string>{"job.json"});
  EXPECT_EQ(a.value("out"), "r.json");
  EXPECT_TRUE(a.flag("progress"));
  EXPECT_TRUE(a.has("experiment"));
  EXPECT_EQ(a.values("experiment"), (std::vector<std::string>{"a.json", "b.json"}));
  EXPECT_EQ(a.value("experiment"), "b.json");  // the last one given
  EXPECT_FALSE(a.has("title"));
  EXPECT_EQ(a.value("title"), std::nullopt);
}

TEST(CommandArgs, AnEmptyInlineValueIsAValue) {
  const CommandArgs a({"--out="}, kSpec);
  EXPECT_EQ(a.value("out"), "");
}

TEST(CommandArgs, DoubleDashEndsTheOptions) {
  const CommandArgs a({"--progress", "--", "--out", "-", "--"}, kSpec);
  EXPECT_EQ(a.positionals(), (std::vector<std::string>{"--out", "-", "--"}));
  EXPECT_FALSE(a.has("out"));
}

TEST(CommandArgs, ErrorsNameTheOption) {
  EXPECT_EQ(error_of({"--bogus"}), "unknown option '--bogus'");
  EXPECT_EQ(error_of({"-x"}), "unknown option '-x'");
  EXPECT_EQ(error_of({"job.json", "--out"}), "option --out needs a value");
  EXPECT_EQ(error_of({"--progress=yes"}), "option --progress takes no value");
  EXPECT_EQ(error_of({"-"}), "");  // "-" (standard input) is a positional
}

}  // namespace
}  // namespace scree
