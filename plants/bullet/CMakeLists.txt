# The Bullet plant: Bullet 3 in double precision (Debian's -float64 libraries; never mixed with
# the single-precision ones, so BT_USE_DOUBLE_PRECISION is set for the whole plants library).
find_package(Bullet REQUIRED)
foreach(library BulletDynamics BulletCollision LinearMath)
  find_library(HANDOVER_${library}_FLOAT64 NAMES ${library}-float64 REQUIRED)
  list(APPEND handover_bullet_float64 ${HANDOVER_${library}_FLOAT64})
endforeach()
target_sources(handover_plants PRIVATE
  bullet_plant.cpp
  bullet_plant_config.cpp
  bullet_scene.cpp
  contact_mode.cpp
  wam4_multibody.cpp
)
target_include_directories(handover_plants PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_definitions(handover_plants PRIVATE BT_USE_DOUBLE_PRECISION)
target_link_libraries(handover_plants PRIVATE ${handover_bullet_float64})
