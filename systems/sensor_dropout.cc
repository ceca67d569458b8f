#include "hpomdp/systems/sensor_dropout.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace hpomdp {

SensorDropout::SensorDropout(int size, std::vector<TimeWindow> windows)
    : windows_(std::move(windows)) {
  if (size < 1) {
    throw std::invalid_argument("SensorDropout: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  for (size_t i = 0; i < windows_.size(); ++i) {
    const TimeWindow& w = windows_[i];
    if (!std::isfinite(w.start) || !std::isfinite(w.end) || !(w.start < w.end)) {
      throw std::invalid_argument("SensorDropout: window " + std::to_string(i) + " [" +
                                  std::to_string(w.start) + ", " + std::to_string(w.end) +
                                  ") must have finite start < end");
    }
  }
  DeclareVectorInputPort("z", size);
  DeclareVectorOutputPort("z", size, &SensorDropout::CalcMeasurement, kInputsTicket | kTimeTicket);
  DeclareVectorOutputPort("valid", 1, &SensorDropout::CalcValid, kTimeTicket);
}

bool SensorDropout::IsDropped(double t) const {
  for (const TimeWindow& w : windows_) {
    if (t >= w.start && t < w.end) return true;
  }
  return false;
}

void SensorDropout::CalcMeasurement(const Context& context, Eigen::VectorXd* z) const {
  if (IsDropped(context.get_time())) {
    z->setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    *z = measurement_input().Eval(context);
  }
}

void SensorDropout::CalcValid(const Context& context, Eigen::VectorXd* valid) const {
  (*valid)(0) = IsDropped(context.get_time()) ? 0.0 : 1.0;
}

}  // namespace hpomdp
