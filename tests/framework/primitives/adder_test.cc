#include "rled/framework/primitives/adder.h"

#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"

namespace rled {
namespace {

using test::V;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class AdderTest : public ::testing::Test {
 protected:
  Adder adder_{"sum", 3, 2};
  std::unique_ptr<Context> context_ = adder_.CreateDefaultContext();
};

TEST_F(AdderTest, PortsAreU0ToUnAndY) {
  ASSERT_EQ(adder_.num_input_ports(), 3);
  EXPECT_EQ(adder_.get_input_port(0).get_name(), "u0");
  EXPECT_EQ(adder_.get_input_port(2).get_name(), "u2");
  EXPECT_EQ(adder_.get_input_port(1).size(), 2);
  ASSERT_EQ(adder_.num_output_ports(), 1);
  EXPECT_EQ(adder_.GetOutputPort("y").size(), 2);
  EXPECT_EQ(adder_.num_inputs(), 3);
  EXPECT_EQ(adder_.signs(), (std::vector<double>{1, 1, 1}));
}

TEST_F(AdderTest, EveryInputFeedsThrough) {
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(adder_.HasDirectFeedthrough(i, 0)) << "input " << i;
}

TEST_F(AdderTest, SumsTheInputs) {
  adder_.get_input_port(0).FixValue(context_.get(), V({1.0, 2.0}));
  adder_.get_input_port(1).FixValue(context_.get(), V({10.0, 20.0}));
  adder_.get_input_port(2).FixValue(context_.get(), V({0.5, -0.25}));
  EXPECT_EQ(adder_.get_output_port(0).Eval(*context_), V({11.5, 21.75}));
}

TEST(Adder, SignedInputsMakeASummingJunction) {
  Adder error("e", {+1, -1}, 2);
  auto context = error.CreateDefaultContext();
  error.get_input_port(0).FixValue(context.get(), V({1.0, 2.0}));
  error.get_input_port(1).FixValue(context.get(), V({0.25, 5.0}));
  EXPECT_EQ(error.get_output_port(0).Eval(*context), V({0.75, -3.0}));
}

TEST(Adder, SignStringAsSimulinkWritesIt) {
  Adder junction("j", "-+-", 1);
  EXPECT_EQ(junction.signs(), (std::vector<double>{-1, 1, -1}));
  auto context = junction.CreateDefaultContext();
  junction.get_input_port(0).FixValue(context.get(), V({1.0}));
  junction.get_input_port(1).FixValue(context.get(), V({4.0}));
  junction.get_input_port(2).FixValue(context.get(), V({0.5}));
  EXPECT_EQ(junction.get_output_port(0).Eval(*context), V({2.5}));
}

TEST(Adder, OneInputIsTheIdentity) {
  Adder single("one", 1, 2);
  auto context = single.CreateDefaultContext();
  single.get_input_port(0).FixValue(context.get(), V({-3.0, 4.0}));
  EXPECT_EQ(single.get_output_port(0).Eval(*context), V({-3.0, 4.0}));
}

TEST(Adder, RejectsBadCountsSizesAndSigns) {
  EXPECT_THAT([] { Adder("sum", 0, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': num_inputs = 0 must be >= 1")));
  EXPECT_THAT([] { Adder("sum", 2, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': size = 0 must be >= 1")));
  EXPECT_THAT([] { Adder("sum", std::vector<double>{}, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': number of signs = 0 must be >= 1")));
  EXPECT_THAT([] { Adder("sum", {1.0, 2.0}, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': signs[1] = 2 is neither +1 nor -1")));
  EXPECT_THAT([] { Adder("sum", "+x", 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': sign string \"+x\" has 'x' at position 1")));
  EXPECT_THAT([] { Adder("sum", "", 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Adder 'sum': number of signs = 0 must be >= 1")));
}

}  // namespace
}  // namespace rled
