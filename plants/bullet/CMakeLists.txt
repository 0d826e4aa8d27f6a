# The Bullet plant: Bullet 3 in double precision (Debian's -float64 libraries, never mixed with
# the single-precision ones). Only these sources include Bullet's headers (the public headers
# speak Eigen), so only they are compiled with BT_USE_DOUBLE_PRECISION.
find_package(Bullet REQUIRED)
foreach(library BulletDynamics BulletCollision LinearMath)
  find_library(HANDOVER_${library}_FLOAT64 NAMES ${library}-float64 REQUIRED)
  list(APPEND handover_bullet_float64 ${HANDOVER_${library}_FLOAT64})
endforeach()
target_sources(handover_plants PRIVATE
  bullet_frames.cpp
  bullet_plant.cpp
  bullet_plant_config.cpp
  bullet_scene.cpp
  contact_mode.cpp
  transfer_outcome.cpp
  wam4_multibody.cpp
)
set_source_files_properties(bullet_scene.cpp wam4_multibody.cpp TARGET_DIRECTORY handover_plants PROPERTIES
  COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION
  COMPILE_OPTIONS "-isystem;${BULLET_INCLUDE_DIRS}")
target_link_libraries(handover_plants PRIVATE ${handover_bullet_float64} nlohmann_json::nlohmann_json)
