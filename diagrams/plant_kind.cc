#include "hpomdp/diagrams/plant_kind.h"

namespace hpomdp {

const PlantRecorder& PlantKind::recorder() const {
  static const PlantRecorder defaults;
  return defaults;
}

}  // namespace hpomdp
