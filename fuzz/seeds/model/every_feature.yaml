sinew_model: 1
name: every feature
units: {length: cm, angle: deg, area: cm2, stress: kPa, mass: kg}
functions:
  - {name: lift, kind: simm_spline, x: [0, 0.5, 1, 1.5], y: [0, 0.01, 0.03, 0.02]}
  - {name: ramp, kind: piecewise_linear, x: [-1, 0, 1], y: [0.5, 0, 0.25]}
  - {name: half, kind: linear, slope: 0.5, intercept: 0.1}
  - {name: bend, kind: polynomial, coefficients: [0.1, -0.2, 1, 0], scale: 2}
  - {name: fixed, kind: constant, value: 0.02}
bodies:
  - {name: base}
  - {name: arm, parent: base, mass: 2, centre_of_mass: [0, -10, 0]}
  - {name: hand, parent: arm, mass: 0.5, centre_of_mass: [0, -5, 0]}
joints:
  - name: shoulder
    type: custom
    parent: base
    child: arm
    reference: {origin: [0, 0, 0]}
    coordinates:
      - {name: elevation, range: [0, 150], default: 10}
      - {name: rotation, range: [-60, 60], default: 0, driver: coupled, coupled_to: elevation, function: half}
      - {name: slide, motion: translational, range: [-2, 2], default: 0.5, clamped: false}
      - {name: held, range: [-10, 10], default: 5, driver: locked}
    axes:
      - {motion: rotation, axis: [0, 0, 1], coordinate: elevation}
      - {motion: rotation, axis: [0, 1, 0], coordinate: rotation, function: bend}
      - {motion: rotation, axis: [1, 0, 0], constant: 15}
      - {motion: rotation, axis: [1, 1, 0], coordinate: held}
      - {motion: translation, axis: [1, 0, 0], coordinate: slide}
      - {motion: translation, axis: [0, 1, 0], coordinate: elevation, function: fixed}
      - {motion: translation, axis: [0, 0, 1], constant: 1.5}
  - name: elbow
    type: hinge
    parent: arm
    child: hand
    reference: {origin: [0, -30, 0], rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}
    coordinates:
      - {name: flexion, range: [0, 140], default: 0}
    axes:
      - {motion: rotation, axis: [0.6, 0.8, 0], coordinate: flexion, function: ramp}
hand: {body: hand, point: [0, -5, 0]}
obstacles:
  - {name: head, body: arm, shape: sphere, centre: [0, 0, 0], radius: 2.5, rotation: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
  - {name: shaft, body: arm, shape: cylinder, centre: [1, -15, 0], rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], radius: 1, length: 8, side: [0, -1, 0]}
  - {name: old_style, body: arm, shape: cylinder, centre: [0, -20, 0], axis: [0, 0, 1], radius: 1, length: 5, side: [1, 0, 0]}
muscles:
  - name: "flexor: deep #1"
    pcsa: 5
    optimal_fibre_length: 12
    tendon_slack_length: 20
    pennation_angle: 8
    lines:
      - name: flexor
        origin: {body: base, point: [2, 3, 0], moving: {coordinate: elevation, frame: {origin: [0, 1, 0]}, x: lift, z: ramp}}
        insertion: {body: hand, point: [1, -3, 0]}
        path:
          - {obstacle: head}
          - {via: {body: arm, point: [2, -10, 0], active: {coordinate: elevation, range: [20, 120]}}}
          - {obstacle: shaft}
          - {via: {body: arm, point: [1, -25, 0], moving: {coordinate: slide, y: ramp}}}
import_notes:
  - "a note: with a colon"
  - 'another, with "quotes", a back\slash and a tab	here'
