#include "rled/framework/primitives/multiplexer.h"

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

class MultiplexerTest : public ::testing::Test {
 protected:
  Multiplexer mux_{"mux", std::vector<int>{2, 1, 3}};
  std::unique_ptr<Context> context_ = mux_.CreateDefaultContext();
};

TEST_F(MultiplexerTest, InputsAreNumberedAndTheOutputIsTheirTotalSize) {
  ASSERT_EQ(mux_.num_input_ports(), 3);
  EXPECT_EQ(mux_.get_input_port(0).get_name(), "u0");
  EXPECT_EQ(mux_.get_input_port(2).get_name(), "u2");
  EXPECT_EQ(mux_.get_input_port(1).size(), 1);
  ASSERT_EQ(mux_.num_output_ports(), 1);
  EXPECT_EQ(mux_.GetOutputPort("y").size(), 6);
  EXPECT_EQ(mux_.input_offset(0), 0);
  EXPECT_EQ(mux_.input_offset(1), 2);
  EXPECT_EQ(mux_.input_offset(2), 3);
}

TEST_F(MultiplexerTest, EveryInputFeedsThrough) {
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(mux_.HasDirectFeedthrough(i, 0)) << "input " << i;
}

TEST_F(MultiplexerTest, ConcatenatesInPortOrder) {
  mux_.get_input_port(0).FixValue(context_.get(), V({1.0, 2.0}));
  mux_.get_input_port(1).FixValue(context_.get(), V({3.0}));
  mux_.get_input_port(2).FixValue(context_.get(), V({4.0, 5.0, 6.0}));
  EXPECT_EQ(mux_.get_output_port(0).Eval(*context_), V({1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
}

TEST(Multiplexer, NamedInputs) {
  Multiplexer state("state", {{"q", 2}, {"qdot", 2}});
  EXPECT_EQ(state.GetInputPort("q").get_index(), 0);
  EXPECT_EQ(state.GetInputPort("qdot").get_index(), 1);
  auto context = state.CreateDefaultContext();
  state.GetInputPort("q").FixValue(context.get(), V({0.1, 0.2}));
  state.GetInputPort("qdot").FixValue(context.get(), V({-1.0, -2.0}));
  EXPECT_EQ(state.GetOutputPort("y").Eval(*context), V({0.1, 0.2, -1.0, -2.0}));
}

TEST(Multiplexer, RejectsNoInputsBadSizesAndBadNames) {
  EXPECT_THAT([] { Multiplexer("mux", std::vector<int>{}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Multiplexer 'mux': needs at least one input port")));
  EXPECT_THAT([] { Multiplexer("mux", std::vector<int>{2, 0}); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Multiplexer 'mux': input 1 'u1' has size 0; must be >= 1")));
  EXPECT_THAT([] { Multiplexer("mux", {{"q", 2}, {"q", 2}}); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Multiplexer 'mux': input 1: port name 'q' is used twice")));
  EXPECT_THAT([] { Multiplexer("mux", {{"q", 2}, {"", 2}}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Multiplexer 'mux': input 1 has an empty name")));
}

}  // namespace
}  // namespace rled
