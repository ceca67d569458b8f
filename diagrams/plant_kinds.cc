#include "hpomdp/diagrams/plant_kinds.h"

#include <mutex>
#include <stdexcept>
#include <string>

#include "hpomdp/diagrams/hybrid_plant_kind.h"
#include "hpomdp/diagrams/insertion_plant_kind.h"

namespace hpomdp {

namespace {

// The registered kinds, built-in ones first; appended to only.
struct Registry {
  std::mutex mutex;
  std::vector<std::shared_ptr<const PlantKind>> kinds{std::make_shared<HybridPlantKind>(),
                                                      std::make_shared<InsertionPlantKind>()};
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

std::vector<std::shared_ptr<const PlantKind>> PlantKinds() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.kinds;
}

const PlantKind& FindPlantKind(std::string_view name) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::string known;
  for (const auto& kind : r.kinds) {
    if (kind->name() == name) return *kind;
    known += (known.empty() ? "" : ", ") + kind->name();
  }
  throw std::invalid_argument("unknown plant kind '" + std::string(name) + "' (known: " + known +
                              ")");
}

void RegisterPlantKind(std::shared_ptr<const PlantKind> kind) {
  if (kind == nullptr || kind->format() == nullptr) {
    throw std::invalid_argument("RegisterPlantKind: a kind needs its format (PlantFormat)");
  }
  if (kind->format()->kind() != kind->name()) {
    throw std::invalid_argument("RegisterPlantKind: kind '" + kind->name() +
                                "' has the format of '" + kind->format()->kind() + "'");
  }
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& known : r.kinds) {
    if (known->name() == kind->name()) {
      throw std::invalid_argument("RegisterPlantKind: plant kind '" + kind->name() +
                                  "' is registered already");
    }
  }
  RegisterPlantFormat(kind->format());
  r.kinds.push_back(std::move(kind));
}

}  // namespace hpomdp
