#include "core/comma_list.hpp"

#include <gtest/gtest.h>

namespace scree {
namespace {

using List = std::vector<std::string>;

TEST(CommaList, ItemsInOrderWithEmptyOnesDropped) {
  EXPECT_EQ(split_comma_list("a,b"), (List{"a", "b"}));
  EXPECT_EQ(split_comma_list("rolling_resistance"), (List{"rolling_resistance"}));
  EXPECT_EQ(split_comma_list(",a,,b,"), (List{"a", "b"}));
  EXPECT_EQ(split_comma_list(" a, b"), (List{" a", " b"}));  // spaces are the items' own
  EXPECT_TRUE(split_comma_list("").empty());
  EXPECT_TRUE(split_comma_list(",,").empty());
}

}  // namespace
}  // namespace scree
