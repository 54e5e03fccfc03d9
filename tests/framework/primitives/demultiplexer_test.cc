#include "rled/framework/primitives/demultiplexer.h"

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

class DemultiplexerTest : public ::testing::Test {
 protected:
  Demultiplexer demux_{"demux", std::vector<int>{2, 1, 3}};
  std::unique_ptr<Context> context_ = demux_.CreateDefaultContext();
};

TEST_F(DemultiplexerTest, InputIsTheTotalSizeAndOutputsAreNumbered) {
  ASSERT_EQ(demux_.num_input_ports(), 1);
  EXPECT_EQ(demux_.GetInputPort("u").size(), 6);
  ASSERT_EQ(demux_.num_output_ports(), 3);
  EXPECT_EQ(demux_.get_output_port(0).get_name(), "y0");
  EXPECT_EQ(demux_.get_output_port(2).get_name(), "y2");
  EXPECT_EQ(demux_.get_output_port(0).size(), 2);
  EXPECT_EQ(demux_.get_output_port(1).size(), 1);
  EXPECT_EQ(demux_.get_output_port(2).size(), 3);
  EXPECT_EQ(demux_.output_offset(2), 3);
}

TEST_F(DemultiplexerTest, EveryOutputFeedsThrough) {
  for (int j = 0; j < 3; ++j) EXPECT_TRUE(demux_.HasDirectFeedthrough(0, j)) << "output " << j;
}

TEST_F(DemultiplexerTest, SplitsIntoConsecutiveSegments) {
  demux_.get_input_port(0).FixValue(context_.get(), V({1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
  EXPECT_EQ(demux_.get_output_port(0).Eval(*context_), V({1.0, 2.0}));
  EXPECT_EQ(demux_.get_output_port(1).Eval(*context_), V({3.0}));
  EXPECT_EQ(demux_.get_output_port(2).Eval(*context_), V({4.0, 5.0, 6.0}));
}

TEST(Demultiplexer, NamedOutputs) {
  Demultiplexer split("split", {{"q", 2}, {"qdot", 1}});
  auto context = split.CreateDefaultContext();
  split.get_input_port(0).FixValue(context.get(), V({0.1, 0.2, -3.0}));
  EXPECT_EQ(split.GetOutputPort("q").Eval(*context), V({0.1, 0.2}));
  EXPECT_EQ(split.GetOutputPort("qdot").Eval(*context), V({-3.0}));
}

TEST(Demultiplexer, RejectsNoOutputsBadSizesAndBadNames) {
  EXPECT_THAT([] { Demultiplexer("demux", std::vector<int>{}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Demultiplexer 'demux': needs at least one output port")));
  EXPECT_THAT([] { Demultiplexer("demux", std::vector<int>{-1}); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Demultiplexer 'demux': output 0 'y0' has size -1; must be >= 1")));
  EXPECT_THAT([] { Demultiplexer("demux", {{"a", 1}, {"a", 1}}); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Demultiplexer 'demux': output 1: port name 'a' is used twice")));
}

}  // namespace
}  // namespace rled
