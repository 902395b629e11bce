# How the DAS4 bone meshes are placed in the frames of sinew's default model
# (models/default_arm.yaml), read by sinew-mesh-convert (studio/tools/convert_meshes.cpp).
#
# For each bone:
#   vtp:              the DAS4 geometry file (AbdnBiomechEng/arm-model, Geometry/, MIT).
#   geometry_frame:   the PhysicalOffsetFrame the mesh hangs from in das4_v4.osim (translation m,
#                     orientation = OpenSim body-fixed X-Y-Z angles, rad): mesh -> DAS4 body.
#   landmarks:        the same anatomical point in the DAS4 body frame (das4_v4.osim) and in
#                     the sinew body frame (default_arm.yaml). An `axis` landmark is a joint
#                     axis through a point: it adds the point 5 cm along the axis.
# The DAS4 body -> sinew body transform is the least-squares rigid fit of the landmarks
# (translation only when they are fewer than three points); the converter prints the fit and
# every residual in mm. DAS4's shoulder girdle is DAS3's (same joint centres), its arm comes
# from the Holzbaur et al. (2005) model turned into the DAS axes, so the humerus, ulna and
# radius need a real fit.
bones:
  - body: thorax
    vtp: ground_ribs.vtp
    geometry_frame: {translation: [0, 0, 0], orientation: [0, 1.57, 0]}   # thorax_geom_frame_1
    landmarks:
      - {name: SC joint centre, das4: [0.0014, -0.0152, 0.0028], sinew: [0.0014, -0.0152, 0.0028]}  # sc1 / SC
      - {name: thorax centre of mass, das4: [0, -0.1486, 0.0591], sinew: [0, -0.1486, 0.0591]}      # thorax mass_center
  # The DAS4 clavicle mesh is 15.9 cm from end to end, but DAS4 and DAS3 put AC 21.0 cm from SC
  # (ac1 / AC at [0.2077 -0.0001 0.0282]): drawn as it is, it stops 5 cm short of the acromion.
  # So it is stretched along its length (not thickened) to span SC-AC: the medial end on SC,
  # the lateral end on AC.
  - body: clavicle
    vtp: rclavicle.vtp
    geometry_frame: {translation: [0, 0, 0], orientation: [0, 0, 0]}
    stretch: true
    landmarks:
      - {name: SC joint centre, das4_extreme: [-1, 0, 0], sinew: [0, 0, 0]}
      - {name: AC joint centre, das4_extreme: [1, 0, 0], sinew: [0.2077, -0.0001, 0.0282]}
  - body: scapula
    vtp: rscapula.vtp
    geometry_frame: {translation: [0, 0, 0], orientation: [0, 0, 0]}
    landmarks:
      - {name: AC joint centre, das4: [0, 0, 0], sinew: [0, 0, 0]}
      - {name: GH joint centre, das4: [0.002, -0.023, -0.0439], sinew: [0.002, -0.023, -0.0439]}     # gh1 / GH
  - body: humerus
    vtp: rhumerus.vtp
    geometry_frame: {translation: [0, 0, 0], orientation: [0, 0, 0]}
    landmarks:
      - {name: GH joint centre, das4: [0, 0, 0], sinew: [0, 0, 0]}
      - {name: elbow centre, das4: [-0.0123, -0.2904, -0.0061], sinew: [0.0058, -0.2907, 0.0049]}    # hu / UH
      - name: elbow flexion axis
        axis: {das4: [[-0.0123, -0.2904, -0.0061], [0.99810825, 0.03660001, -0.04940001]],
               sinew: [[0.0058, -0.2907, 0.0049], [0.99977, 0.00845, -0.01991]]}
  - body: ulna
    vtp: rulna.vtp
    geometry_frame: {translation: [0, 0, 0], orientation: [0, 0.2, 0]}     # ulna_r_geom_frame_1
    landmarks:
      - {name: elbow centre, das4: [0, 0, 0], sinew: [0, 0, 0]}
      - {name: radio-ulnar joint centre, das4: [0.02, -0.011503, -0.0004], sinew: [0.0171, -0.0133, -0.0163]}  # ur / UR
      - name: elbow flexion axis
        axis: {das4: [[0, 0, 0], [0.99810825, 0.03660001, -0.04940001]], sinew: [[0, 0, 0], [0.99977, 0.00845, -0.01991]]}
      # The pronation axis runs from the radial head to the ulna's head at the wrist: a point
      # 23 cm down it (forearm length) keeps the distal ulna by the wrist. DAS3's axis leans
      # 9 deg further forwards than DAS4's (Holzbaur's), so this landmark is what turns the ulna.
      - name: pronation axis
        axis: {das4: [[0.02, -0.011503, -0.0004], [-0.0206, 0.9988, 0.045]],
               sinew: [[0.0171, -0.0133, -0.0163], [-0.1133, 0.9741, 0.1959]], length: -0.23}
  - body: radius
    vtp: rradius.vtp
    geometry_frame: {translation: [0.015, 0, 0], orientation: [1, -1.5, 1]}   # radius_r_geom_frame_1
    landmarks:
      - {name: radio-ulnar joint centre, das4: [0, 0, 0], sinew: [0, 0, 0]}
      - {name: wrist (hand origin), das4: [0.025, -0.242, -0.018], sinew: [0.0169, -0.2251, -0.0712]}  # radiocarpal / hand
      - name: pronation axis
        axis: {das4: [[0, 0, 0], [-0.0206, 0.9988, 0.045]], sinew: [[0, 0, 0], [-0.1133, 0.9741, 0.1959]]}
