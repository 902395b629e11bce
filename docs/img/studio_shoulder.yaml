sinew_scenario: 1
posture: {GH.z: 60, UH: 70}
torques: {GH.z: 45, GH.x: 10, UH: 40}
show_frames: false
show_obstacles: true
view: {target: [0.12, -0.1, 0.05], distance: 0.85, yaw: 140, pitch: 20}
