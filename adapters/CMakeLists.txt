# Adapters wrap one third-party library each; their headers stay inside.
add_subdirectory(urdf)     # tinyxml2: URDF -> KinematicModel
add_subdirectory(config)   # yaml-cpp: robot and mission configuration
add_subdirectory(mujoco)   # MuJoCo: simulation, MJCF -> KinematicModel, RobotIo
add_subdirectory(render)   # MuJoCo + EGL: headless RGB-D rendering
add_subdirectory(viewer)   # MuJoCo + GLFW: interactive window when a display exists
add_subdirectory(report)   # CSV, gnuplot plots, HTML report, ffmpeg video
if(MARIONETTE_WITH_KDL)
  add_subdirectory(kdl)    # Orocos KDL: cross-checks and benchmark baseline
endif()
