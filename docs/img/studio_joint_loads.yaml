sinew_scenario: 1
posture: {GH.z: 40, UH: 60}
hand_load: [0, -20, 0]
show_frames: false
show_obstacles: false
view: {target: [0.12, -0.12, 0.08], distance: 0.7, yaw: 140, pitch: 25}
