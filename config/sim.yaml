# Parameters of the sim node (placard_discovery.sim.Simulator on the ROS graph).
world: office_small        # default: office_small -- world name (worlds/NAME.yaml) or path
seed: 0                    # default: 0 -- appearance (materials, lights, placard style) and noise
step: 0.02                 # default: 0.02 [s] -- simulated time per step (/clock, /odom, tf)
camera_rate: 10.0          # default: 10.0 [Hz] -- simulated-time rate of the RGB-D frames
real_time_factor: 1.0      # default: 1.0 -- simulated / wall-clock speed; 0 = as fast as possible
cmd_timeout: 0.5           # default: 0.5 [s] -- stop when no /cmd_vel came for this long
odometry: realistic        # default: realistic -- wheel odometry errors drawn per seed | ideal
localization: ground_truth # default: ground_truth -- map -> odom: ground_truth | odometry (identity) | none
publish_map_to_odom: true  # default: true -- false: localization none (another node gives map -> odom)
# start: [x, y, yaw]       # default: the world's start [m, m, rad] (no value: left out here)
frames:
  map: map                 # default: map
  odom: odom               # default: odom
  base: base_link          # default: base_link
  camera: camera_link      # default: camera_link
  optical: camera_rgb_optical_frame   # default: camera_rgb_optical_frame
camera:
  model: ideal             # default: ideal -- ideal | realistic (blur, exposure, noise, lens, JPEG, Kinect depth)
  width: 640               # default: 640 [px]
  height: 480              # default: 480 [px]
  fovy_deg: 45.0           # default: 45.0 [deg] vertical field of view (58 deg horizontal)
  z: 1.25                  # default: 1.25 [m] height of the camera above the floor
  x: 0.0                   # default: 0.0 [m] forward offset from base_link
  tilt: 0.0                # default: 0.0 [rad] pitch down
  depth_noise: true        # default: true -- sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m
  rgb_noise: true          # default: true
robot:
  radius: 0.25             # default: 0.25 [m]
  max_v: 0.5               # default: 0.5 [m/s]
  max_omega: 1.0           # default: 1.0 [rad/s]
  max_acc: 1.0             # default: 1.0 [m/s^2]
  max_alpha: 3.0           # default: 3.0 [rad/s^2]
