#include "hpomdp/systems/insertion/insertion_contact_mode.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

InsertionContactMode::InsertionContactMode() {
  DeclareVectorInputPort("contact", 4);
  DeclareVectorOutputPort("mode", 1, &InsertionContactMode::CalcMode, kInputsTicket);
}

void InsertionContactMode::CalcMode(const Context& context, Eigen::VectorXd* mode) const {
  const double code = contact_input().Eval(context)(0);
  const double surface = static_cast<double>(InsertionContact::kSurface);
  if (!(code >= 0 && code <= surface) || code != std::round(code)) {
    throw std::invalid_argument("InsertionContactMode: input 'contact' has code " +
                                std::to_string(code) + ", expected a whole number in [0, 4]");
  }
  (*mode)(0) = code == surface ? 0.0 : code;
}

}  // namespace hpomdp
