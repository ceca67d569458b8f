#include "hpomdp/systems/demultiplexer.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/systems/multiplexer.h"

namespace hpomdp {
namespace {

TEST(DemultiplexerTest, SplitsIntoEqualPieces) {
  const Demultiplexer demux(6, 2);
  ASSERT_EQ(demux.num_output_ports(), 3);
  auto context = demux.CreateDefaultContext();
  Eigen::VectorXd u(6);
  u << 1, 2, 3, 4, 5, 6;
  demux.input().FixValue(context.get(), u);
  EXPECT_EQ(demux.get_output_port(0).Eval(*context), Eigen::Vector2d(1, 2));
  EXPECT_EQ(demux.get_output_port(1).Eval(*context), Eigen::Vector2d(3, 4));
  EXPECT_EQ(demux.get_output_port(2).Eval(*context), Eigen::Vector2d(5, 6));
  EXPECT_EQ(demux.get_output_port(2).get_name(), "y2");
}

TEST(DemultiplexerTest, SplitsIntoGivenSizes) {
  const Demultiplexer demux(std::vector<int>{1, 3});
  EXPECT_EQ(demux.input().size(), 4);
  auto context = demux.CreateDefaultContext();
  demux.input().FixValue(context.get(), Eigen::Vector4d(-1, 7, 8, 9));
  EXPECT_EQ(demux.get_output_port(0).Eval(*context), Eigen::VectorXd::Constant(1, -1));
  EXPECT_EQ(demux.get_output_port(1).Eval(*context), Eigen::Vector3d(7, 8, 9));
}

TEST(DemultiplexerTest, ScalarSplitByDefaultAndAllTableEntriesWork) {
  const int n = Demultiplexer::kMaxOutputs;
  const Demultiplexer demux(n);
  ASSERT_EQ(demux.num_output_ports(), n);
  auto context = demux.CreateDefaultContext();
  demux.input().FixValue(context.get(), Eigen::VectorXd::LinSpaced(n, 0.0, n - 1.0));
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(demux.get_output_port(i).Eval(*context)(0), static_cast<double>(i));
  }
}

TEST(DemultiplexerTest, MuxThenDemuxIsIdentityInADiagram) {
  DiagramBuilder builder;
  auto* mux = builder.AddNamedSystem<Multiplexer>("mux", std::vector<int>{2, 1});
  auto* demux = builder.AddNamedSystem<Demultiplexer>("demux", std::vector<int>{2, 1});
  builder.Connect(mux->output(), demux->input());
  builder.ExportInput(mux->get_input_port(0), "a");
  builder.ExportInput(mux->get_input_port(1), "b");
  builder.ExportOutput(demux->get_output_port(0), "a_out");
  builder.ExportOutput(demux->get_output_port(1), "b_out");
  auto diagram = builder.Build("mux_demux");
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(0.5, -0.5));
  diagram->get_input_port(1).FixValue(context.get(), Eigen::VectorXd::Constant(1, 3.0));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(0.5, -0.5));
  EXPECT_EQ(diagram->get_output_port(1).Eval(*context)(0), 3.0);
}

TEST(DemultiplexerTest, BadArgumentsThrow) {
  EXPECT_THROW(Demultiplexer(5, 2), std::invalid_argument);
  EXPECT_THROW(Demultiplexer(0, 1), std::invalid_argument);
  EXPECT_THROW(Demultiplexer(4, 0), std::invalid_argument);
  EXPECT_THROW(Demultiplexer(std::vector<int>{}), std::invalid_argument);
  EXPECT_THROW(Demultiplexer(std::vector<int>{1, -1}), std::invalid_argument);
  EXPECT_THROW(Demultiplexer(Demultiplexer::kMaxOutputs + 1), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
