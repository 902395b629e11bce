sinew_scenario: 1
posture: {GH.z: 60, UH: 70}
torques: {GH.z: 45, GH.x: 10, UH: 40}
view: {target: [0.22, -0.2, 0.0], distance: 1.6, yaw: 35, pitch: 12}
