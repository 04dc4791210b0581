# Fetch planning joints' limits in MoveIt's joint_limits.yaml format (read by robot.yaml
# `joint_limits: joint_limits.yaml`). The numbers are those of the Fetch MoveIt config
# (fetch_ros, fetch_moveit_config/config/joint_limits.yaml); see README.md. Where max_velocity is
# below the URDF's <limit velocity> it replaces it (all but the torso and the shoulder pan).
joint_limits:
  torso_lift_joint:
    has_velocity_limits: true
    max_velocity: 0.1
    has_acceleration_limits: true
    max_acceleration: 0.5
  shoulder_pan_joint:
    has_velocity_limits: true
    max_velocity: 1.256
    has_acceleration_limits: true
    max_acceleration: 1.5
  shoulder_lift_joint:
    has_velocity_limits: true
    max_velocity: 1.0
    has_acceleration_limits: true
    max_acceleration: 1.0
  upperarm_roll_joint:
    has_velocity_limits: true
    max_velocity: 1.57
    has_acceleration_limits: true
    max_acceleration: 1.5
  elbow_flex_joint:
    has_velocity_limits: true
    max_velocity: 1.5
    has_acceleration_limits: true
    max_acceleration: 1.5
  forearm_roll_joint:
    has_velocity_limits: true
    max_velocity: 1.57
    has_acceleration_limits: true
    max_acceleration: 1.5
  wrist_flex_joint:
    has_velocity_limits: true
    max_velocity: 2.26
    has_acceleration_limits: true
    max_acceleration: 2.5
  wrist_roll_joint:
    has_velocity_limits: true
    max_velocity: 2.26
    has_acceleration_limits: true
    max_acceleration: 2.5
