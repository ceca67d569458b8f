#include "hpomdp/systems/demultiplexer.h"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/systems/indexed_port_name.h"

namespace hpomdp {

namespace {

std::vector<int> EqualSizes(int size, int output_size) {
  if (output_size < 1) {
    throw std::invalid_argument("Demultiplexer: argument 'output_size' must be positive (got " +
                                std::to_string(output_size) + ")");
  }
  if (size < 1 || size % output_size != 0) {
    throw std::invalid_argument("Demultiplexer: argument 'size' (" + std::to_string(size) +
                                ") must be a positive multiple of 'output_size' (" +
                                std::to_string(output_size) + ")");
  }
  return std::vector<int>(size / output_size, output_size);
}

using Calc = void (Demultiplexer::*)(const Context&, Eigen::VectorXd*) const;

}  // namespace

Demultiplexer::Demultiplexer(int size, int output_size)
    : Demultiplexer(EqualSizes(size, output_size)) {}

Demultiplexer::Demultiplexer(std::vector<int> output_sizes) : sizes_(std::move(output_sizes)) {
  if (sizes_.empty()) {
    throw std::invalid_argument("Demultiplexer: argument 'output_sizes' must not be empty");
  }
  if (static_cast<int>(sizes_.size()) > kMaxOutputs) {
    throw std::invalid_argument("Demultiplexer: at most " + std::to_string(kMaxOutputs) +
                                " outputs are supported (argument 'output_sizes' has " +
                                std::to_string(sizes_.size()) + ")");
  }
  int total = 0;
  for (size_t i = 0; i < sizes_.size(); ++i) {
    if (sizes_[i] < 1) {
      throw std::invalid_argument("Demultiplexer: argument 'output_sizes'[" + std::to_string(i) +
                                  "] must be positive (got " + std::to_string(sizes_[i]) + ")");
    }
    starts_.push_back(total);
    total += sizes_[i];
  }
  DeclareVectorInputPort("u0", total);
  DeclareOutputs();
}

void Demultiplexer::DeclareOutputs() {
  static const std::array<Calc, kMaxOutputs> table =
      []<int... I>(std::integer_sequence<int, I...>) {
    return std::array<Calc, kMaxOutputs>{&Demultiplexer::CalcOutputAt<I>...};
  }
  (std::make_integer_sequence<int, kMaxOutputs>{});
  for (size_t i = 0; i < sizes_.size(); ++i) {
    DeclareVectorOutputPort(IndexedPortName('y', static_cast<int>(i)), sizes_[i], table[i],
                            kInputsTicket);
  }
}

void Demultiplexer::CalcOutput(const Context& context, int index, Eigen::VectorXd* y) const {
  *y = input().Eval(context).segment(starts_[index], sizes_[index]);
}

}  // namespace hpomdp
