#include "rled/framework/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/tests/framework/test_systems.h"

namespace rled {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testing::PassThrough;
using testing::PartialFeedthrough;
using testing::TestIntegrator;

TEST(DiagramBuilderTest, AddSystemReturnsTypedPointerAndOwns) {
  DiagramBuilder builder("d");
  TestIntegrator* integrator = builder.AddSystem<TestIntegrator>("int", 2);
  EXPECT_EQ(integrator->get_name(), "int");
  EXPECT_EQ(builder.num_systems(), 1);
}

TEST(DiagramBuilderTest, ConnectSizeMismatchNamesBothPortsAndSizes) {
  DiagramBuilder builder("d");
  auto* motors = builder.AddSystem<PassThrough>("motors", 6);
  auto* arm = builder.AddSystem<PassThrough>("arm", 7);
  EXPECT_THAT([&] { builder.Connect(motors->get_output_port(), arm->get_input_port()); },
              ThrowsMessage<std::logic_error>(ContainsRegex(
                  "Connect: output 'y' \\(0\\) of 'motors' has size 6 but input 'u' \\(0\\) of 'arm' has size 7")));
}

TEST(DiagramBuilderTest, InputConnectedTwiceNamesExistingSource) {
  DiagramBuilder builder("d");
  auto* a = builder.AddSystem<PassThrough>("a", 1);
  auto* b = builder.AddSystem<PassThrough>("b", 1);
  auto* c = builder.AddSystem<PassThrough>("c", 1);
  builder.Connect(*a, *c);
  EXPECT_THAT([&] { builder.Connect(*b, *c); },
              ThrowsMessage<std::logic_error>(ContainsRegex(
                  "input 'u' \\(0\\) of 'c' is already connected to output 'y' \\(0\\) of 'a'")));
  builder.ExportInput(a->get_input_port(), "in");
  EXPECT_THAT([&] { builder.Connect(*b, *a); },
              ThrowsMessage<std::logic_error>(ContainsRegex("already exported as diagram input 'in'")));
}

TEST(DiagramBuilderTest, PortOfForeignSystemIsRejected) {
  DiagramBuilder builder("d");
  DiagramBuilder other("other");
  auto* mine = builder.AddSystem<PassThrough>("mine", 1);
  auto* foreign = other.AddSystem<PassThrough>("foreign", 1);
  EXPECT_THAT([&] { builder.Connect(*foreign, *mine); },
              ThrowsMessage<std::logic_error>(
                  ContainsRegex("Connect: system 'foreign' is not in builder 'd' \\(add it with AddSystem first\\)")));
  EXPECT_THAT([&] { builder.ExportOutput(foreign->get_output_port()); },
              ThrowsMessage<std::logic_error>(ContainsRegex("ExportOutput: system 'foreign' is not in builder 'd'")));
}

TEST(DiagramBuilderTest, DuplicateSystemNamesAreRejected) {
  DiagramBuilder builder("d");
  builder.AddSystem<PassThrough>("gain", 1);
  EXPECT_THAT([&] { builder.AddSystem<PassThrough>("gain", 1); },
              ThrowsMessage<std::logic_error>(ContainsRegex("builder 'd' already has a system named 'gain'")));
}

TEST(DiagramBuilderTest, UnconnectedInputsAreAllListedAtBuild) {
  DiagramBuilder builder("d");
  builder.AddSystem<PassThrough>("a", 1);
  builder.AddSystem<PartialFeedthrough>("p");
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(ContainsRegex(
                  "Build: in diagram 'd', these inputs are neither connected nor exported:\n"
                  "  input 'u' \\(0\\) of 'a'\n  input 'a' \\(0\\) of 'p'\n  input 'b' \\(1\\) of 'p'")));
}

TEST(DiagramBuilderTest, AlgebraicLoopListsTheWholeCycle) {
  DiagramBuilder builder("loop");
  auto* a = builder.AddSystem<PassThrough>("a", 1);
  auto* b = builder.AddSystem<PassThrough>("b", 1);
  auto* c = builder.AddSystem<PassThrough>("c", 1);
  builder.Connect(*a, *b);
  builder.Connect(*b, *c);
  builder.Connect(*c, *a);
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(ContainsRegex(
                  "algebraic loop in diagram 'loop': "
                  "'a' output 'y' -> 'b' input 'u' -> 'b' output 'y' -> 'c' input 'u' -> 'c' output 'y' -> "
                  "'a' input 'u' -> 'a' output 'y'")));
}

TEST(DiagramBuilderTest, StateOnlyOutputBreaksTheLoop) {
  DiagramBuilder builder("loop");
  auto* a = builder.AddSystem<PassThrough>("a", 1);
  auto* integrator = builder.AddSystem<TestIntegrator>("int", 1);
  builder.Connect(*a, *integrator);
  builder.Connect(*integrator, *a);
  EXPECT_NO_THROW(builder.Build());
}

TEST(DiagramBuilderTest, PerInputFeedthroughIsRespected) {
  // p.constant -> p.b is a self-loop through an input that 'constant' does not read.
  DiagramBuilder builder("d");
  auto* p = builder.AddSystem<PartialFeedthrough>("p");
  builder.Connect(p->GetOutputPort("constant"), p->GetInputPort("b"));
  builder.ExportInput(p->GetInputPort("a"));
  builder.ExportOutput(p->GetOutputPort("a_copy"));
  builder.ExportOutput(p->GetOutputPort("constant"));
  auto diagram = builder.Build();
  EXPECT_TRUE(diagram->HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(diagram->HasDirectFeedthrough(0, 1));

  DiagramBuilder looping("d2");
  auto* q = looping.AddSystem<PartialFeedthrough>("q");
  looping.Connect(q->GetOutputPort("a_copy"), q->GetInputPort("a"));
  looping.ExportInput(q->GetInputPort("b"));
  EXPECT_THAT([&] { looping.Build(); },
              ThrowsMessage<std::logic_error>(
                  ContainsRegex("'q' output 'a_copy' -> 'q' input 'a' -> 'q' output 'a_copy'")));
}

TEST(DiagramBuilderTest, BuildTwiceAndUseAfterBuildAreErrors) {
  DiagramBuilder builder("d");
  builder.AddSystem<testing::Decay>("decay", 1.0, 1.0);
  auto diagram = builder.Build();
  EXPECT_THAT([&] { builder.Build(); },
              ThrowsMessage<std::logic_error>(HasSubstr("Build: builder 'd' has already built its diagram")));
  EXPECT_THAT([&] { builder.AddSystem<PassThrough>("late", 1); },
              ThrowsMessage<std::logic_error>(HasSubstr("AddSystem: builder 'd' has already built")));
}

TEST(DiagramBuilderTest, ExportNamesMustBeUniqueAndSizesMustMatch) {
  DiagramBuilder builder("d");
  auto* a = builder.AddSystem<PassThrough>("a", 1);
  auto* b = builder.AddSystem<PassThrough>("b", 1);
  auto* c = builder.AddSystem<PassThrough>("c", 2);
  builder.ExportInput(a->get_input_port(), "in");
  EXPECT_THAT([&] { builder.ExportInput(b->get_input_port(), "in"); },
              ThrowsMessage<std::logic_error>(HasSubstr("already has a diagram input named 'in'")));
  builder.ConnectInput("in", b->get_input_port());  // fan-out
  EXPECT_THAT([&] { builder.ConnectInput("in", c->get_input_port()); },
              ThrowsMessage<std::logic_error>(
                  ContainsRegex("diagram input 'in' has size 1 but input 'u' \\(0\\) of 'c' has size 2")));
  EXPECT_THAT([&] { builder.ConnectInput("nope", c->get_input_port()); },
              ThrowsMessage<std::logic_error>(HasSubstr("has no diagram input named 'nope'")));
  builder.ExportOutput(a->get_output_port(), "out");
  EXPECT_THAT([&] { builder.ExportOutput(b->get_output_port(), "out"); },
              ThrowsMessage<std::logic_error>(HasSubstr("already has a diagram output named 'out'")));
}

}  // namespace
}  // namespace rled
