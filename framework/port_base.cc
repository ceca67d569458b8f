#include "hpomdp/framework/port_base.h"

#include <stdexcept>
#include <utility>

#include "hpomdp/framework/system.h"

namespace hpomdp {

PortBase::PortBase(const char* direction, const System* system, int index, std::string name,
                   PortDataType type, int size, std::unique_ptr<AbstractValue> model)
    : system_(system),
      index_(index),
      name_(std::move(name)),
      data_type_(type),
      size_(size),
      model_(std::move(model)),
      direction_(direction) {}

std::string PortBase::GetFullDescription() const {
  return std::string(direction_) + " port '" + name_ + "' of system " +
         system_->GetSystemPathname();
}

void PortBase::ThrowIfAbstract() const {
  if (data_type_ != PortDataType::kVector) {
    throw std::logic_error(GetFullDescription() + " is abstract (" + model_->type_name() +
                           "); use Eval<T>()");
  }
}

}  // namespace hpomdp
