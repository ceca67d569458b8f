#include "hpomdp/scenario/plant_format.h"

#include <mutex>
#include <stdexcept>

#include "hpomdp/scenario/insertion_plant_format.h"

namespace hpomdp {

namespace {

// The registered formats, built-in ones first; appended to only.
struct Registry {
  std::mutex mutex;
  std::vector<std::shared_ptr<const PlantFormat>> formats{InsertionPlantFormat()};
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

std::vector<std::shared_ptr<const PlantFormat>> PlantFormats() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.formats;
}

std::shared_ptr<const PlantFormat> FindPlantFormat(std::string_view kind) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& format : r.formats) {
    if (format->kind() == kind) return format;
  }
  return nullptr;
}

void RegisterPlantFormat(std::shared_ptr<const PlantFormat> format) {
  if (format == nullptr) throw std::invalid_argument("RegisterPlantFormat: null format");
  if (format->kind() == "hybrid") {
    throw std::invalid_argument("RegisterPlantFormat: 'hybrid' is the scenario's own plant kind");
  }
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& known : r.formats) {
    if (known->kind() == format->kind()) {
      throw std::invalid_argument("RegisterPlantFormat: plant kind '" + format->kind() +
                                  "' is registered already");
    }
  }
  r.formats.push_back(std::move(format));
}

}  // namespace hpomdp
