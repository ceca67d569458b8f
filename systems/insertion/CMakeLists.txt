# insertion: the Bullet scene of the paper's Domain II (landing gear into the wing). Bullet is
# linked here only; the rest of the tree does not need it.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
hpomdp_add_library(insertion
  INCLUDE_SUBDIR systems/insertion
  SOURCES
    insertion_contact_mode.cc
    insertion_scene.cc
    insertion_world.cc
  PUBLIC_DEPS Eigen3::Eigen hpomdp::framework
  PRIVATE_DEPS PkgConfig::BULLET)
