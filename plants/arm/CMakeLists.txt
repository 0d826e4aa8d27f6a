# The two-arm CVODE plant: both WAM4 arms, the object and the grasps; the arms' sensors.
target_sources(handover_plants PRIVATE
  encoder_observation.cpp
  grasp_attachments.cpp
  two_arm_dynamics.cpp
  two_arm_plant.cpp
  two_arm_plant_config.cpp
)
