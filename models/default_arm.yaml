# sinew default model: right shoulder girdle and arm.
#
# Sources
#  [DAS3]  Chadwick, Blana, Kirsch, van den Bogert (2014) Real-time simulation of
#          three-dimensional shoulder girdle and arm dynamics. IEEE TBME 61:1947-1956.
#          Dynamic Arm Simulator release 2 model file (das3.osim) and its model_struct
#          (thorax ellipsoid, scapular contact points). Geometry: Dutch Shoulder Group data
#          (Klein Breteler, Spoor, van der Helm 1999, J Biomech 32:1191).
#  [AAOS]  Greene & Heckman (1994) The clinical measurement of joint motion, AAOS.
#  [Pearl] Pearl, Harris, Lippitt, Sidles, Harryman, Matsen (1992) A system for describing
#          positions of the humerus relative to the thorax and its use in the presentation of
#          several functionally important arm positions. J Shoulder Elbow Surg 1:113-118.
#  [Gill]  Gill, Shanahan, Tucker, Buchbinder, Hill (2020) Shoulder range of movement in the
#          general population. BMC Musculoskelet Disord 21:676 (2404 adults, inclinometer).
#  [Vairo] Vairo, Duffey, Owens, Cameron (2012) Clinical descriptive measures of shoulder range
#          of motion for a healthy, young and physically active cohort. Sports Med Arthrosc
#          Rehabil Ther Technol 4:33 (548 men, 74 women, goniometer).
#
# Frames: every body frame is the DAS3 body frame: origin at the body's proximal joint centre,
# axes parallel to the thorax frame (x right/lateral, y up, z backwards/posterior) when all
# DAS3 angles are zero. Ball joints here use the Euler order z, y, x (DAS3 uses y, z, x), so
# DAS3 angles were converted by composing DAS3's rotation and decomposing it again.
# docs/conventions.md explains every frame and sign.
sinew_model: 1
name: sinew default right arm
units: {length: m, angle: deg, area: cm2, stress: kPa, mass: kg}
gravity: [0, -9.81, 0]
max_stress: 600          # seed eq. 3.16 (Berme et al. 1987)

bodies:                  # masses and centres of mass: [DAS3] body segment parameters
  - {name: thorax, mass: 20.0, centre_of_mass: [0, -0.1486, 0.0591]}
  - {name: clavicle, parent: thorax, mass: 0.156, centre_of_mass: [0.0983, 0.0167, 0.0042]}
  - {name: scapula, parent: clavicle, mass: 0.7054, centre_of_mass: [-0.053, -0.0229, -0.0247]}
  - {name: humerus, parent: scapula, mass: 2.0519, centre_of_mass: [0.0064, -0.0776, -0.0036]}
  - {name: ulna, parent: humerus, mass: 0.5464, centre_of_mass: [-0.0003, -0.0634, -0.0039]}
  - {name: radius, parent: ulna, mass: 0.5464, centre_of_mass: [0.0106, -0.1179, -0.0129]}
  - {name: hand, parent: radius, mass: 0.525, centre_of_mass: [0.0006, -0.0905, -0.0365]}

joints:
  # Sterno-clavicular joint: centre from [DAS3] (sc1 location in thorax). SC angles are the
  # clavicle's orientation in the thorax frame: z elevation, y protraction (+) / retraction (-),
  # x axial rotation. Default: [DAS3] default posture converted to z-y-x. Ranges: from [DAS3]
  # (SC_y -65..-19, SC_z 5..30, SC_x 0..83 deg in y-z-x order), converted, then narrowed in x
  # (axial rotation) to where the scapulothoracic contact has an anatomical solution with AC.z
  # at its default: beyond about 30 deg of axial rotation the scapula, hanging from the AC
  # joint, can only touch the thorax flipped over (checked on a grid of SC postures).
  - name: SC
    type: ball
    parent: thorax
    child: clavicle
    reference: {origin: [0.0014, -0.0152, 0.0028]}
    coordinates:
      z: {range: [-10, 40], default: 5.99071438}
      y: {range: [-65, -15], default: -33.34176643}
      x: {range: [-5, 30], default: 29.61326795}

  # Acromio-clavicular joint: centre from [DAS3] (AC at [0.2077 -0.0001 0.0282] in the clavicle).
  # Not set by the user: solved by the scapulothoracic contact below. Ranges: [DAS3] (AC_y
  # 33..69, AC_z -22..20, AC_x -17..18 deg), used to report, never to clamp a contact solution.
  # Defaults: the contact solution at the default SC posture (AC.z from the [DAS3] default).
  - name: AC
    type: ball
    parent: clavicle
    child: scapula
    reference: {origin: [0.2077, -0.0001, 0.0282]}
    coordinates:
      z: {range: [-22, 20], default: 0.65460403}
      y: {range: [33, 69], default: 58.78164878}
      x: {range: [-20, 18], default: -9.72818379}

  # Gleno-humeral joint: centre from [DAS3] ([0.002 -0.023 -0.0439] in the scapula). The
  # reference frame is turned so that GH = 0 hangs the humerus with its frame parallel to the
  # thorax at the default girdle posture: rotation = (world_R_scapula at rest)^T. Then GH.z is
  # abduction (+), GH.x flexion (+), GH.y internal (+) / external (-) rotation.
  # Ranges: GH.z from [DAS3] GH_z elevation (-30..84 deg), widened to 90, and narrowed below to 0:
  # GH.z = 0 hangs the humerus against the side of the trunk ([AAOS]: adduction 0 deg from the
  # anatomical position; the arm cannot adduct through the trunk). Measured at GH.y = 0, default
  # girdle: GH.z = -15 puts the humerus 15 % of the radii inside the DAS3 thorax ellipsoid at
  # GH.x 0..20 deg, GH.z = 0 keeps it outside over GH.x -60..120. GH.x, GH.y: [AAOS] shoulder
  # flexion/extension and rotation, less the scapular share (engineering choice). Box limits on
  # Euler angles cannot exclude every trunk collision (GH.y near +-90 makes GH.x a frontal-plane
  # swing): the humerothoracic limits below bound where the arm may go (docs/muscles.md).
  - name: GH
    type: ball
    parent: scapula
    child: humerus
    reference:
      origin: [0.002, -0.023, -0.0439]
      rotation: [[0.790773749, 0.513071307, -0.333818381], [-0.447347331, 0.856654746, 0.256949434], [0.417800482, -0.053856105, 0.906941165]]
    coordinates:
      z: {range: [0, 90], default: 0}
      y: {range: [-90, 90], default: 0}
      x: {range: [-60, 120], default: 0}

  # Ulno-humeral (elbow) hinge: centre and axis from [DAS3] (EL_x axis [0.99977 0.00845
  # -0.01991] in the humerus, which points laterally, from UH towards the humero-radial joint).
  # z = that axis; positive = flexion. Range: [AAOS] 0..140 deg ([DAS3]: 5..140).
  - name: UH
    type: hinge
    parent: humerus
    child: ulna
    reference:
      origin: [0.0058, -0.2907, 0.0049]
      rotation: [[-0.019910633, -0.008448292, 0.999766069], [0.000000000, 0.999964298, 0.008449967], [-0.999801764, 0.000168244, -0.019909922]]
    local:
      origin: [0, 0, 0]
      rotation: [[-0.019910633, -0.008448292, 0.999766069], [0.000000000, 0.999964298, 0.008449967], [-0.999801764, 0.000168244, -0.019909922]]
    coordinates:
      UH: {range: [0, 140], default: 0}

  # Ulno-radial (forearm) hinge: origin and axis from [DAS3] (radius at [0.0171 -0.0133 -0.0163]
  # in the ulna, PS_y axis [-0.1133 0.9741 0.1959], pointing proximally, towards HR).
  # z = that axis; positive = pronation. UR = 0 is the neutral forearm (thumb forward):
  # [DAS3] PS_y = UR + 90 deg (PS_y 5..160 deg: supinated to pronated), so the reference
  # frame is the local frame turned 90 deg about z.
  - name: UR
    type: hinge
    parent: ulna
    child: radius
    reference:
      origin: [0.0171, -0.0133, -0.0163]
      rotation: [[0.000000000, -0.993561369, -0.113295213], [0.197161171, -0.111071351, 0.974058842], [-0.980371089, -0.022337417, 0.195891723]]
    local:
      origin: [0, 0, 0]
      rotation: [[0.993561369, 0.000000000, -0.113295213], [0.111071351, 0.197161171, 0.974058842], [0.022337417, -0.980371089, 0.195891723]]
    coordinates:
      UR: {range: [-85, 70], default: 0}

  # The hand is fixed to the distal radius ([DAS3] hand_r location in radius).
  - {name: hand, type: weld, parent: radius, child: hand, reference: {origin: [0.0169, -0.2251, -0.0712]}}

# Scapulothoracic contact (SPEC §1): AC.y and AC.x are solved so that the two medial-border
# guide points lie on the thorax ellipsoid; AC.z (upward rotation) follows the rhythm.
# Ellipsoid and points: [DAS3] model_struct (thorax_center, thorax_radii, TSprojection near
# trigonum spinae, AIprojection near angulus inferior).
scapulothoracic:
  joint: AC
  scapula: scapula
  humerus: humerus
  thorax: {body: thorax, centre: [0, -0.1486, 0.0591], radii: [0.147, 0.2079, 0.0944]}
  guide_points: [[-0.1274, -0.0228, -0.0346], [-0.1257, -0.1223, -0.0275]]
  # Default: AC.z held at its default (a fixed value, ratio 0). A scapulohumeral rhythm adds
  # ratio x GH elevation (Inman et al. 1944 report about 1 deg of scapular rotation for 2 deg
  # at the glenohumeral joint, i.e. ratio 0.5, counted against humerothoracic elevation).
  # The regression form [dGB] sets the scapula's lateral (upward) rotation on the thorax, Sz
  # (DSEM Y-Z-X angles, thorax frame), from the humerus's thoracohumeral elevation Hz and plane of
  # elevation Hy (DSEM Y-Z-Y), all three AC angles then solved with the contact:
  #   rhythm: {offset: 30.8686254, elevation: 0.396, plane: -0.079}
  # The published equation is Sz = 3.095 - 0.079 Hy + 0.396 Hz + 0.414 S0z (S0z = 10.67 deg, the
  # DSEM rest), whose constant and rest term give a DSEM subject's angle in the Delft model's
  # landmark frame. This model's scapula frame is DAS3's, not that frame: built from the DSEM
  # cadaver's AA, TS and AI (glenoid_scap.m), the landmark frame lies 16.5 deg from it (best fit of
  # GH->TS and GH->AI), and the DSEM rest angles put TS and AI off this thorax ellipsoid
  # (f = 0.66 and 0.79). So only the slopes carry over; the offset is this model's own rest
  # (Sz = 30.8686254 deg at the default posture, where GH = 0 hangs the humerus along the thorax
  # y axis, Hz = 0). AnyBody shifts the same regression by constant offsets (AMMR JntSR.any).
  # It is not the default because SC is the user's: with the clavicle held at its default, the
  # AC joint alone must give the scapula's whole lateral rotation on the thorax (AC.z 54 deg at
  # GH.z 50, against DAS3's AC.z range -22..20 deg), and past GH.z ~55 deg (Hz ~ 80 deg) no contact
  # pose exists; in the Delft model most of that rotation comes from the clavicle (its elevation,
  # retraction and axial rotation, DAS3 axclav.m). docs/conventions.md.
  # The form that drives the clavicle too (`--rhythm`; docs/conventions.md, model file
  # `clavicle: {protraction: {...}, elevation: {...}}`) imposes [dGB]'s clavicle protraction
  # (-0.242 Hz + 0.120 Hy) and elevation (+0.123 Hz - 0.046 Hy) as well, from this model's rest,
  # holds AC.z and solves SC and AC together; it is an option, not yet the default (SC would no
  # longer be the user's).
  #  [dGB] de Groot & Brand (2001) A three-dimensional regression model of the shoulder rhythm.
  #        Clin Biomech 16:735-743 (10 subjects, 23 humerus positions); coefficients as coded in
  #        DAS3's estimate_shoulder_angles.m.
  rhythm: {offset: 0.65460403, ratio: 0}
  # Conoid ligament, from the clavicle's conoid tubercle (origin, clavicle frame) to the base of
  # the coracoid (insertion, scapula frame): [DAS3] model_struct conoid_origin and
  # conoid_insertion. The girdle's equilibrium holds it as a tension of unknown size >= 0 along
  # the line between them (as AnyBody's reaction; docs/joint_loads.md): only the line is used.
  # Held by default, so that SC and AC are balanced about every axis (--no-conoid leaves it out
  # and SC.y to the joint, as the seed's problem).
  # DAS3's spring (conoid_length 0.0174 m at rest, conoid_stiffness 80000 N/m, chosen to match
  # cadaver force-displacement data, Harris et al. 2000, Am J Sports Med 28:103) is not: with
  # these two points the ligament is at least 24.5 mm long over DAS3's whole AC range (AC_y,
  # AC_z, AC_x box), 46.9 mm at DAS3's default posture and 58.0 mm at this model's, so at rest
  # length 17.4 mm it would always pull with 570 N or more.
  conoid: {origin: [0.1365, 0.0206, 0.0136], insertion: [-0.0536, -0.0009, -0.0266]}

# Humerothoracic range of motion (docs/model_file.md, Range of motion): where the humerus may point and
# turn relative to the thorax, over the GH box above, whatever the girdle posture. Plane of
# elevation 0 = coronal (abduction), +90 = forward flexion, -90 = extension ([Pearl]'s globe);
# elevation from the hanging arm; rotation positive internal, neutral = forearm forward.
limits:
  humerothoracic:
    humerus: humerus
    elbow: UH                  # the long axis runs from the GH centre to the elbow centre
    max_elevation:             # [plane, max elevation], deg; linear between, round the globe
      - [-88, 55]              # [Pearl] maximum extension (plane -88, elevation 55)
      - [-69, 56]              # [Pearl] maximum reach up the back
      - [0, 151.5]             # [Gill] active abduction, right arm, men (mean)
      - [55, 148]              # [Pearl] maximal elevation
      - [90, 161.5]            # [Gill] active flexion, right arm, men (mean)
      - [124, 90]              # [Pearl] cross-body adduction
    rotation:                  # [elevation, max internal, max external], deg; linear, held beyond
      - [0, 70, 77]            # arm at the side: internal [AAOS] 70; external [Vairo] ER0 77 (median, men, dominant)
      - [90, 55, 100]          # 90 deg abduction: [Vairo] IR 55, ER 100 (medians, men, dominant)
    # The DAS3 thorax ellipsoid is the scapula's gliding surface and reaches in front of the
    # sternum and beside the ribs (docs/muscles.md): across the body (planes beyond about 110 and
    # below -145 at the default girdle) and, with the clavicle retracted or elevated, beside the
    # trunk it holds directions the published ranges allow. The humerus (GH centre to elbow
    # centre) must stay outside it.
    clear_of_thorax: true

# Glenoid (docs/joint_loads.md): where the glenohumeral reaction must point to keep the head in
# the socket. Scapula frame, metres.
#  centre: the glenoid fossa's centre. The DSEM cadaver data give it only in their own global
#    frame (mid-point of the glenoid articular surface, 23.1 mm from the GH centre; van der Helm
#    1994, as listed in [DAS3]'s glenoid_scap.m), with no landmark known in both that frame and
#    the [DAS3] scapula frame, so it is derived here from the [DAS3] scapula mesh (DAS4
#    rscapula.vtp, MIT, drawn in this frame with no offset): the area-weighted centroid of the
#    triangles within 28 mm of the GH centre whose outward normals lie within 45 deg of the
#    direction to the GH centre (the fossa: 8.8 cm2, 19.4-24.5 mm from the GH centre; the next
#    faces towards the head, under the acromion, start at 31.8 mm). 18.7 mm from the GH centre.
#    tests/loads/glenoid_test.cpp repeats this from the mesh. Carried through the GH-TS-AI
#    triangle instead, the DSEM direction lies 26 deg from this one (the cadaver's triangle
#    differs from this model's by up to 1.8 cm).
#  superior: the glenoid's superior axis, made perpendicular to the normal by the loader: the
#    medial border from AI to TS (the guide points above). The glenoid frame of [DAS3]
#    (glenoid_scap.m) takes its superior axis from the scapula's y axis, perpendicular to AA-TS
#    in the plane of AA, TS and AI; in those DSEM landmarks AI->TS lies in that plane, 2.5 deg
#    from that axis.
#  half_angles: [superior-inferior, anterior-posterior] half-angles of the elliptical cone the
#    force must stay in: 44.37 and 38.55 deg ([DAS3]; Chadwick et al. 2014, as coded by Blana
#    in DAS3's isometric_strength_sim.m: aθ = 0.7744 rad, aφ = 0.6728 rad).
glenoid:
  joint: GH
  centre: [-0.01582, -0.02069, -0.03862]
  superior: [-0.0017, 0.0995, -0.0071]
  half_angles: [44.37, 38.55]

# A hand load acts at the hand's centre of mass ([DAS3]).
hand: {body: hand, point: [0.0006, -0.0905, -0.0365]}

obstacles:
  # Wrap objects taken unchanged from DAS3 (das3_original.osim, Chadwick et al. 2014 IEEE TBME
  # 61:1947; DAS3 body X_r frames = our body frames). A DAS3 cylinder's axis is the z column of
  # its xyz_body_rotation (body-fixed X-Y-Z Euler angles, rad); its `quadrant` becomes `side`
  # (the +-x / +-y column of the same rotation).
  - {name: humeral_head_deltoid, body: humerus, shape: sphere, centre: [0.0022, -0.0009, -0.0018], radius: 0.0272}   # DAS3 "deltoid"
  - {name: humeral_head_cuff, body: humerus, shape: sphere, centre: [-0.0017, 0.0018, -0.0013], radius: 0.0231}   # DAS3 "inf_sup_sub": the rotator cuff and the biceps long head
    # Infraspinatus and teres minor wrap this sphere, not DAS3's "infra_cyl" / "ter_min_cyl"
    # (humerus cylinders along the shaft with quadrant -x, used here until now with that quadrant
    # as `side`): axial rotation turns the line's direction about the cylinder axis through
    # ~180 deg, so it passes parallel to any fixed side, where the side rule switches to the
    # long way round: in 1 deg of GH.y the infraspinatus length jumped by 44-56 mm and the teres
    # minor's by 72-80 mm (GH.y -90..90 at GH.z 0..90, GH.x 30..90). On the sphere the largest
    # change per degree is 0.5 mm; what remains is that in strong internal rotation at high
    # abduction (GH.y > ~50 deg at GH.z 90) both lines roll over the head into weak internal
    # rotators (docs/muscles.md)
  - {name: humerus_shaft, body: humerus, shape: cylinder, centre: [0.00564, -0.06300, -0.00424], axis: [0.00611, -0.99997, 0.00437], radius: 0.01, length: 0.08}
    # DAS3 "ter_lat_pec": teres major, latissimus, pectoralis major. Tuned: length 0.1 -> 0.08 m
    # with the top end kept (centre moved up 10 mm): its lower end reached the teres major origin
    # (inferior angle) in extension and the clavicular pectoralis origin in flexion with internal
    # rotation; every insertion (y -0.042..-0.075 m) stays within the shortened length
  - {name: elbow_posterior, body: ulna, shape: cylinder, centre: [0, 0, 0], axis: [0.99971, 0.01429, -0.0196], radius: 0.019, length: 0.05, side: [-0.0083, 0.96072, 0.2774]}
    # DAS3 "elbow" (quadrant y): triceps. On the ulna, coaxial with the elbow hinge, so it is the seed's distal-humerus cylinder with a side that turns with the ulna
  - {name: elbow_anterior, body: ulna, shape: cylinder, centre: [0, 0, 0], axis: [-0.99971, -0.01429, 0.0196], radius: 0.015, length: 0.05}
    # DAS3 "elbow_circ": brachialis and both biceps heads, coaxial with the elbow hinge
  - {name: elbow_brachioradialis, body: ulna, shape: cylinder, centre: [0, 0, 0], axis: [-0.99971, -0.01429, 0.0196], radius: 0.015, length: 0.05, side: [0, 0, -1]}
    # brachioradialis over the anterior elbow (ours; DAS3 gives it no obstacle, so at full
    # extension it passed 2.4 mm in front of the hinge in neutral and 0.5 mm behind it in
    # pronation, against ~20 mm flexion in Pigeon et al. 1996 and Ramsay et al. 2009).
    # Radius 15 mm: the elbow cylinder MoBL-ARMS (Holzbaur et al. 2005 geometry) wraps
    # brachioradialis over ("ElbowBICBRD", myoarm_body.xml). Coaxial with the hinge, so a
    # wrapped line's flexion arm is the radius. On the ulna with side anterior (ulna -z): seen
    # from the ulna, d = insertion - origin of this line turns by only ~15 deg over UH 0..140
    # (the long forearm part dominates), so the side never comes near d and the sense cannot flip;
    # on elbow_anterior (biceps, brachialis: d follows the humerus) the same side flips at ~100 deg
  # Forearm cylinders: refitted (ours). DAS3's three radius cylinders ("radius", "ulna_radius",
  # "supinator") were placed for OpenSim's quadrant rule; under the side rule (the line must
  # pass the axis on `side`, which fixes the sense it turns about the axis as sign((side x d).axis),
  # d = insertion - origin) a side fixed to the radius turns with it, so near full supination d
  # became parallel to side and the wrap flipped: pronator teres supinated below UR -25 deg,
  # the biceps heads jumped to pronating moment arms below UR -60 / -85 deg.
  # Fix: each cylinder is fixed to the ulna and runs along (or near) the pronation axis (UR
  # joint axis [-0.11330 0.97406 0.19589] through [0.0171 -0.0133 -0.0163] in the ulna). The
  # proximal radius turns about that axis, so a surface of revolution about it is the same
  # whether carried by the ulna or the radius, while `side` is now fixed to the ulna, where
  # the direction d of each line varies over less than 180 deg over UH 0..140, UR -85..70:
  # the side is chosen perpendicular to the middle of that range, so the sense never flips.
  # Radii and sides from a grid search (radius, side angle in 45/30 deg steps; the middle of
  # the range of sides that keep every sign over the UH x UR grid). Result over that grid:
  # pronator teres +4.2..+13.1 mm (DAS3 cylinders: -4.3..+12.8), biceps long -7.8..-0.3 and
  # short -7.8..-0.9 mm (-7.8..+10.1), supinator proximal -10.6..-5.8 mm, distal -14.1..-10.9 mm,
  # all continuous (largest change per degree 0.1 mm).
  - {name: radius_biceps, body: ulna, shape: cylinder, centre: [0.02079, -0.045, -0.02268], axis: [-0.34891, 0.86439, 0.36206], radius: 0.006, length: 0.05, side: [-0.99356, -0.11107, -0.02234]}
    # biceps tendon round the radial neck. Radius 6 mm: the insertion (bicipital tuberosity) is
    # 7.8 mm from the pronation axis. Side: medial. The axis is tilted 18 deg from the pronation
    # axis (10 deg about the ulna x, then 15 deg about z; searched over 5 deg steps): coaxial,
    # near full extension in pronation the long helix from the coracoid reached the elbow and
    # put its tangent point inside elbow_anterior (endpoint inside at 1 in 2000 postures).
  - {name: radius_pronator, body: ulna, shape: cylinder, centre: [0.02428, -0.075, -0.02871], axis: [-0.11330, 0.97406, 0.19589], radius: 0.008, length: 0.11, side: [0, 0.19716, -0.98037]}
    # pronator teres round the anterior forearm, coaxial with the pronation axis: wrapped, its
    # pronation moment arm is the radius, 8 mm (side: anterior)
  - {name: radius_supinator, body: ulna, shape: cylinder, centre: [0.02253, -0.06, -0.02569], axis: [-0.11330, 0.97406, 0.19589], radius: 0.012, length: 0.08, side: [0.70255, -0.06087, 0.70902]}
    # supinator round the radial neck, coaxial with the pronation axis. Radius 12 mm: both
    # proximal attachments lie 14 mm from the axis (DAS3's cylinder held the ulnar origin of
    # supinator_proximal inside it at some postures). Side: posterolateral
  # Thorax cylinders for serratus anterior (ours). DAS3 wraps serratus over its thorax ellipsoid
  # (centre [0, -0.1486, 0.0591], radii [0.147, 0.2079, 0.0944], model_struct.mat); a circular
  # cylinder cannot follow that ellipsoid, so each serratus line has its own vertical cylinder,
  # fitted by a grid search to keep the line as far from the inside of the
  # ellipsoid as possible over a range of shoulder-girdle postures while staying 5 mm inside
  # both attachments. Fit result: the lines still dip up to 14 % of the ellipsoid's radii under
  # its surface (none fits better); a straight line dips up to 30 %.
  - {name: thorax_serratus_upper, body: thorax, shape: cylinder, centre: [0.065, -0.02, 0.075], axis: [0, 1, 0], radius: 0.035, length: 0.12, side: [0.70711, 0, 0.70711]}
  - {name: thorax_serratus_middle, body: thorax, shape: cylinder, centre: [0.075, -0.06, 0.08], axis: [0, 1, 0], radius: 0.04, length: 0.16, side: [0.70711, 0, 0.70711]}
  - {name: thorax_serratus_lower, body: thorax, shape: cylinder, centre: [0.065, -0.15, 0.055], axis: [0, 1, 0], radius: 0.07, length: 0.12, side: [0.70711, 0, 0.70711]}
  # Thorax obstacles for pectoralis and latissimus (ours; DAS3 has none). Straight, or over the
  # humerus shaft alone, these lines cut through the thorax ellipsoid: over 20 000 random postures
  # within the limits with the humerus outside the ellipsoid, their deepest sampled point reaches
  # 0.34-0.81 of its scaled radius (relative to the line's own attachments where the ellipsoid
  # holds them: it reaches above the clavicle and in front of the sternum). One obstacle per line
  # (latissimus upper and middle share one), each fitted by a grid search over spheres and
  # cylinders inside and tangent to the ellipsoid (tangent point in 20-40 deg steps, radius,
  # inset; cylinders also the axis direction in the tangent plane and the length, `side` = the
  # ellipsoid's outward normal), then a random local search, on 3 000 postures (8 000 for the
  # last refinement): keep the deepest point as shallow as possible while every attachment stays
  # 5 mm outside the obstacle, the wrapped arc stays within 1.05 of the radii (the obstacle
  # follows the ribcage rather than lifting the line off it) and every path converges there.
  # Result (20 000 other postures) at each obstacle. A larger or more lateral obstacle would hold
  # the humeral insertion at some posture, so none reaches 0.95. Where the box limits put the
  # humerus inside the ellipsoid, its attachments can lie inside these obstacles (status
  # endpoint_inside).
  - {name: thorax_pectoralis_minor, body: thorax, shape: sphere, centre: [0.0374, -0.0565, 0.0404], radius: 0.0664}
    # upper anterior chest, under pectoralis minor: deepest point 0.64 -> 0.84
  - {name: thorax_pectoralis_clavicular, body: thorax, shape: sphere, centre: [0.0664, -0.0761, 0.0568], radius: 0.0532}
    # upper anterolateral chest, under the clavicular pectoralis major: 0.81 -> 0.89 (its origin on
    # the clavicle lies up to 27 % of the radii inside the ellipsoid)
  - {name: thorax_pectoralis_sternal, body: thorax, shape: cylinder, centre: [0.0233, -0.0307, 0.0689], axis: [-0.44885, 0.87567, 0.17816], radius: 0.0522, length: 0.23, side: [0.34311, 0.35297, -0.87045]}
    # anterolateral chest wall, axis leaning medially towards the top as the ribcage narrows;
    # side anterior: the sternal pectoralis major passes in front of it to the humerus, which
    # can lie behind the chest (extension with retraction): 0.34 -> 0.81
  - {name: thorax_latissimus, body: thorax, shape: cylinder, centre: [0.0426, -0.1713, 0.0206], axis: [-0.38077, 0.91603, 0.12610], radius: 0.1095, length: 0.195, side: [0.35492, 0.01886, 0.93470]}
    # posterolateral chest wall under latissimus upper and middle; side posterior: upper
    # 0.58 -> 0.86, middle 0.46 -> 0.84 (an obstacle each: upper 0.91, but middle only 0.80)
  - {name: thorax_latissimus_lower, body: thorax, shape: sphere, centre: [0.0673, -0.2054, 0.0605], radius: 0.0738}
    # lower lateral ribs under latissimus lower: 0.65 -> 0.86 (a larger sphere, 0.92, reached the
    # humerus shaft at some postures)
# Muscles. Attachments: DAS3 (das3_original.osim) path points in the DAS3 body frames, combined per
# line as the Fmax-weighted centroid of the origins and of the insertions of the DAS3 elements that
# shared/reference/muscle_line_mapping.csv maps to the line (exceptions are noted at the line).
# PCSA: DAS3 states Fmax per element, not PCSA or specific tension. Each muscle gets an effective
# PCSA = (sum of the DAS3 Fmax of its elements) / 60 N/cm2, so that with the default
# max_stress of 600 kPa (seed eq. 3.16) F_max = PCSA * sigma_max reproduces DAS3's strength; each
# line's pcsa_fraction is its elements' share of that Fmax. These areas exceed measured PCSAs
# (e.g. Holzbaur et al. 2005: biceps long 4.5 cm2, anterior deltoid 8.2 cm2), since DAS3's forces
# imply a higher specific tension; scale max_stress to change all strengths at once.
# Strength calibration (fitted, not applied: see the end of this note): each muscle's max_stress
# (specific tension) would be 600 kPa times its group's factor, fitted so that the model's
# maximum isometric moments (sinew strength: by LP, every other axis at zero torque, girdle in
# equilibrium with the conoid ligament held, GH force in the glenoid) meet the published
# dynamometry at DAS3's test postures: shoulder flexion, abduction and rotation from Otis and from
# Garner & Pandy 2001, flexion also from Winters; elbow flexion/extension from Buchanan and
# Amis 1979; pronation/supination from Garner & Pandy 2001 and Winters, as digitised in DAS3's
# make_isometric_curves.m (Chadwick et al. 2014); shoulder adduction 67.9 +- 28.4 N.m from
# Holzbaur et al. 2007 (J Biomech, doi:10.1016/j.jbiomech.2006.11.013), whose variation across
# adults (+-42 %) sets the spread. Fit: ln(model / published mean) of each group's own joint's
# tests under Cauchy's loss (scale ln 1.42), prior 0.1 on ln(factor), factors in [1/4, 4]
# (engine/sinew/validation/strength.hpp; `sinew strength --calibrate` reruns it from 600 kPa and
# prints these numbers). The deltoid and the rotator cuff share a factor, and so do the pronator
# teres and the supinator: fitted apart (measured before the ligament was held, SC.y free), the
# deltoid (0.37) and cuff (1.22) would let the supraspinatus lead abduction torque at 30 deg,
# and the pronator (2.63) and supinator (0.91) would bring in the supinator against the pronator
# teres in elbow flexion at full extension, against the seed's results
# (tests/optimisation/seed_results_test.cpp). Result: 19 -> 21 of 32 tests inside the spread
# (20 -> 21 with SC.y free and no ligament); the 11 outside are postures whose moment arms no
# factor mends (docs/validation.md "Strength"). NOT APPLIED YET (the commented lines below each muscle's
# pcsa): the solver now takes them (`sinew pose --set UH=90 --torque UH=5, 10, 20`, which once
# stalled, is optimal with them), but they gain two tests while the eleven outside need the moment
# arms mended first, and the joint-loads figures quoted in the docs and tests move with them; the
# model keeps DAS3's 600 kPa until those are taken on together.
muscles:
  - name: levator_scapulae
    pcsa: 3.33   # sum of DAS3 Fmax 200 N (lev_scap_1;lev_scap_2) / 60 N/cm2
    # max_stress: 719.9   # strength fit, not applied (above): group scapular, 1.200 x 600 kPa
    lines:
      - name: levator_scapulae   # DAS3 lev_scap_1, lev_scap_2
        # no obstacle (seed, DAS3)
        origin: {body: thorax, point: [0.03376, 0.1362, 0.05902]}
        insertion: {body: scapula, point: [-0.11217, 0.0188, -0.01718]}
  - name: trapezius
    pcsa: 25.35   # sum of DAS3 Fmax 1521 N (trapezius_upper, trapezius_middle, trapezius_lower) / 60 N/cm2
    # max_stress: 719.9   # strength fit, not applied (above): group scapular, 1.200 x 600 kPa
    lines:
      - name: trapezius_upper   # DAS3 trap_clav_1, trap_clav_2, trap_scap_1, trap_scap_2
        # origin: centroid of all four neck/C7 origins (trap_clav_1-2, trap_scap_1-2); insertion: near the AC joint on the scapula (seed), centroid of the acromial insertions of trap_scap_1-2
        pcsa_fraction: 0.2827   # DAS3 Fmax 430 of 1521 N
        origin: {body: thorax, point: [-0.0087, 0.07141, 0.11337]}
        insertion: {body: scapula, point: [-0.02556, 0.0164, -0.00766]}
      - name: trapezius_middle   # DAS3 trap_scap_3, trap_scap_4, trap_scap_5, trap_scap_6
        # no thorax cylinder (DAS3 has none; the seed used one): the chord dips at most a few mm under the thorax ellipsoid
        pcsa_fraction: 0.3682   # DAS3 Fmax 560 of 1521 N
        origin: {body: thorax, point: [-0.00389, 0.02992, 0.12359]}
        insertion: {body: scapula, point: [-0.06574, 0.01178, -0.0016]}
      - name: trapezius_lower   # DAS3 trap_scap_7, trap_scap_8, trap_scap_9, trap_scap10, trap_scap11
        pcsa_fraction: 0.3491   # DAS3 Fmax 531 of 1521 N
        origin: {body: thorax, point: [0.00609, -0.10187, 0.15044]}
        insertion: {body: scapula, point: [-0.08308, 0.00847, -0.00258]}
  - name: rhomboids
    pcsa: 7.23   # sum of DAS3 Fmax 434 N (rhomboid_minor, rhomboid_major) / 60 N/cm2
    # max_stress: 719.9   # strength fit, not applied (above): group scapular, 1.200 x 600 kPa
    lines:
      - name: rhomboid_minor   # DAS3 rhomboid_1
        pcsa_fraction: 0.1175   # DAS3 Fmax 51 of 434 N
        origin: {body: thorax, point: [-0.0091, 0.0627, 0.108]}
        insertion: {body: scapula, point: [-0.11708, -0.00421, -0.01182]}
      - name: rhomboid_major   # DAS3 rhomboid_2, rhomboid_3, rhomboid_4, rhomboid_5
        pcsa_fraction: 0.8825   # DAS3 Fmax 383 of 434 N
        origin: {body: thorax, point: [-0.00034, 0.02186, 0.12828]}
        insertion: {body: scapula, point: [-0.12678, -0.08607, -0.00566]}
  - name: serratus_anterior
    pcsa: 15.78   # sum of DAS3 Fmax 947 N (serratus_anterior_upper, serratus_anterior_middle, serratus_anterior_lower) / 60 N/cm2
    # max_stress: 719.9   # strength fit, not applied (above): group scapular, 1.200 x 600 kPa
    lines:
      - name: serratus_anterior_upper   # DAS3 serr_ant_8, serr_ant_9, serr_ant10, serr_ant11, serr_ant12
        # DAS3 runs serratus scapula -> rib; reversed here. Rib origin: centroid projected radially onto the DAS3 thorax ellipsoid
        pcsa_fraction: 0.3728   # DAS3 Fmax 353 of 947 N
        origin: {body: thorax, point: [0.09889, 0.00467, 0.05319]}
        insertion: {body: scapula, point: [-0.10491, 0.01538, -0.02608]}
        path:
          - {obstacle: thorax_serratus_upper}
      - name: serratus_anterior_middle   # DAS3 serr_ant_7
        # reversed as above; origin projected onto the thorax ellipsoid
        pcsa_fraction: 0.0496   # DAS3 Fmax 47 of 947 N
        origin: {body: thorax, point: [0.1001, -0.0077, 0.0329]}
        insertion: {body: scapula, point: [-0.10351, -0.05008, -0.0046]}
        path:
          - {obstacle: thorax_serratus_middle}
      - name: serratus_anterior_lower   # DAS3 serr_ant_1, serr_ant_2, serr_ant_3, serr_ant_4, serr_ant_5, serr_ant_6
        # reversed as above; origin projected onto the thorax ellipsoid
        pcsa_fraction: 0.5776   # DAS3 Fmax 547 of 947 N
        origin: {body: thorax, point: [0.12551, -0.13389, 0.01041]}
        insertion: {body: scapula, point: [-0.1189, -0.10421, 0.0038]}
        path:
          - {obstacle: thorax_serratus_lower}
  - name: pectoralis_minor
    pcsa: 5.12   # sum of DAS3 Fmax 307 N (4 elements) / 60 N/cm2
    # max_stress: 719.9   # strength fit, not applied (above): group scapular, 1.200 x 600 kPa
    lines:
      - name: pectoralis_minor   # DAS3 pect_min_1, pect_min_2, pect_min_3, pect_min_4
        origin: {body: thorax, point: [0.07515, -0.09185, -0.02278]}
        insertion: {body: scapula, point: [-0.02587, -0.00163, -0.08156]}
        path:
          - {obstacle: thorax_pectoralis_minor}
  - name: pectoralis_major
    pcsa: 19.80   # sum of DAS3 Fmax 1188 N (pectoralis_major_upper_clavicular, pectoralis_major_lower_sternal) / 60 N/cm2
    # max_stress: 712.4   # strength fit, not applied (above): group pectoralis_major, 1.187 x 600 kPa
    lines:
      - name: pectoralis_major_upper_clavicular   # DAS3 pect_maj_c_1, pect_maj_c_2
        pcsa_fraction: 0.2458   # DAS3 Fmax 292 of 1188 N
        origin: {body: clavicle, point: [0.07063, 0.01166, -0.01582]}
        insertion: {body: humerus, point: [0.01156, -0.07534, -0.01653]}
        path:
          - {obstacle: thorax_pectoralis_clavicular}
          - {obstacle: humerus_shaft}
      - name: pectoralis_major_lower_sternal   # DAS3 pect_maj_t_1, pect_maj_t_2, pect_maj_t_3, pect_maj_t_4, pect_maj_t_5, pect_maj_t_6
        pcsa_fraction: 0.7542   # DAS3 Fmax 896 of 1188 N
        origin: {body: thorax, point: [0.01969, -0.09181, -0.02674]}
        insertion: {body: humerus, point: [0.01092, -0.06496, -0.01736]}
        path:
          - {obstacle: thorax_pectoralis_sternal}
          - {obstacle: humerus_shaft}
  - name: coracobrachialis
    pcsa: 7.72   # sum of DAS3 Fmax 463 N (coracobr_1;coracobr_2;coracobr_3) / 60 N/cm2
    # max_stress: 712.4   # strength fit, not applied (above): group pectoralis_major, 1.187 x 600 kPa
    lines:
      - name: coracobrachialis   # DAS3 coracobr_1, coracobr_2, coracobr_3
        origin: {body: scapula, point: [-0.01011, -0.01053, -0.07869]}
        insertion: {body: humerus, point: [-0.00492, -0.15904, -0.00528]}
  - name: supraspinatus
    pcsa: 10.35   # sum of DAS3 Fmax 621 N (4 elements) / 60 N/cm2
    # max_stress: 536.6   # strength fit, not applied (above): group deltoid_rotator_cuff, 0.894 x 600 kPa
    lines:
      - name: supraspinatus   # DAS3 supra_1, supra_2, supra_3, supra_4
        origin: {body: scapula, point: [-0.07718, 0.01581, -0.02369]}
        insertion: {body: humerus, point: [0.01638, 0.01673, -0.00757]}
        path:
          - {obstacle: humeral_head_cuff}
  - name: deltoid
    pcsa: 55.12   # sum of DAS3 Fmax 3307 N (deltoid_anterior, deltoid_lateral, deltoid_posterior) / 60 N/cm2
    # max_stress: 536.6   # strength fit, not applied (above): group deltoid_rotator_cuff, 0.894 x 600 kPa
    lines:
      - name: deltoid_anterior   # DAS3 delt_clav_1, delt_clav_2, delt_clav_3, delt_clav_4
        pcsa_fraction: 0.1527   # DAS3 Fmax 505 of 3307 N
        origin: {body: clavicle, point: [0.13635, 0.02168, 0.00224]}
        insertion: {body: humerus, point: [0.01633, -0.10807, -0.01045]}
        path:
          - {obstacle: humeral_head_deltoid}
      - name: deltoid_lateral   # DAS3 delt_scap_5, delt_scap_6, delt_scap_7, delt_scap_8, delt_scap_9, delt_scap10, delt_scap11
        pcsa_fraction: 0.5259   # DAS3 Fmax 1739 of 3307 N
        origin: {body: scapula, point: [0.01317, 0.00493, -0.02368]}
        insertion: {body: humerus, point: [0.01745, -0.10706, -0.00116]}
        path:
          - {obstacle: humeral_head_deltoid}
      - name: deltoid_posterior   # DAS3 delt_scap_1, delt_scap_2, delt_scap_3, delt_scap_4
        pcsa_fraction: 0.3214   # DAS3 Fmax 1063 of 3307 N
        origin: {body: scapula, point: [-0.03879, 0.00293, -0.00113]}
        insertion: {body: humerus, point: [0.015, -0.09919, 0.00621]}
        path:
          - {obstacle: humeral_head_deltoid}
  - name: infraspinatus
    pcsa: 23.87   # sum of DAS3 Fmax 1432 N (6 elements) / 60 N/cm2
    # max_stress: 536.6   # strength fit, not applied (above): group deltoid_rotator_cuff, 0.894 x 600 kPa
    lines:
      - name: infraspinatus   # DAS3 infra_1, infra_2, infra_3, infra_4, infra_5, infra_6
        origin: {body: scapula, point: [-0.09842, -0.0463, -0.00569]}
        insertion: {body: humerus, point: [0.01794, 0.01552, 0.00822]}
        path:
          - {obstacle: humeral_head_cuff}
  - name: subscapularis
    pcsa: 23.85   # sum of DAS3 Fmax 1431 N (11 elements) / 60 N/cm2
    # max_stress: 536.6   # strength fit, not applied (above): group deltoid_rotator_cuff, 0.894 x 600 kPa
    lines:
      - name: subscapularis   # DAS3 subscap_1, subscap_2, subscap_3, subscap_4, subscap_5, subscap_6, subscap_7, subscap_8, subscap_9, subscap10, subscap11
        # the middle (humeral) points of subscap_1-3 dropped: the cuff sphere does their work
        origin: {body: scapula, point: [-0.0903, -0.05364, -0.01264]}
        insertion: {body: humerus, point: [-0.00183, 0.00549, -0.02562]}
        # tuned: the centroid of the 11 insertions lies 0.8 mm inside the cuff sphere (a centroid of
        # points on a sphere is inside it), so it was moved radially out to 1.5 mm above the
        # surface (the DAS3 centroid: [-0.00182, 0.00515, -0.02335])
        path:
          - {obstacle: humeral_head_cuff}
  - name: teres_minor
    pcsa: 8.28   # sum of DAS3 Fmax 497 N (ter_min_1;ter_min_2;ter_min_3) / 60 N/cm2
    # max_stress: 536.6   # strength fit, not applied (above): group deltoid_rotator_cuff, 0.894 x 600 kPa
    lines:
      - name: teres_minor   # DAS3 ter_min_1, ter_min_2, ter_min_3
        origin: {body: scapula, point: [-0.0533, -0.05867, -0.01213]}
        insertion: {body: humerus, point: [0.02668, -0.00476, 0.00849]}
        path:
          - {obstacle: humeral_head_cuff}
  - name: teres_major
    pcsa: 10.13   # sum of DAS3 Fmax 608 N (4 elements) / 60 N/cm2
    # max_stress: 614.2   # strength fit, not applied (above): group latissimus_teres_major, 1.024 x 600 kPa
    lines:
      - name: teres_major   # DAS3 ter_maj_1, ter_maj_2, ter_maj_3, ter_maj_4
        origin: {body: scapula, point: [-0.0888, -0.09864, -0.00788]}
        insertion: {body: humerus, point: [-0.00498, -0.06829, -0.00961]}
        path:
          - {obstacle: humerus_shaft}
  - name: latissimus_dorsi
    pcsa: 9.37   # sum of DAS3 Fmax 562 N (latissimus_dorsi_upper, latissimus_dorsi_middle, latissimus_dorsi_lower) / 60 N/cm2
    # max_stress: 614.2   # strength fit, not applied (above): group latissimus_teres_major, 1.024 x 600 kPa
    lines:
      - name: latissimus_dorsi_upper   # DAS3 lat_dorsi_1, lat_dorsi_2
        pcsa_fraction: 0.2562   # DAS3 Fmax 144 of 562 N
        origin: {body: thorax, point: [0.01176, -0.16921, 0.14991]}
        insertion: {body: humerus, point: [0.00184, -0.04191, -0.0174]}
        path:
          - {obstacle: thorax_latissimus}
          - {obstacle: humerus_shaft}
      - name: latissimus_dorsi_middle   # DAS3 lat_dorsi_3, lat_dorsi_4
        pcsa_fraction: 0.4004   # DAS3 Fmax 225 of 562 N
        origin: {body: thorax, point: [0.01565, -0.27684, 0.13442]}
        insertion: {body: humerus, point: [0.00181, -0.04166, -0.01741]}
        path:
          - {obstacle: thorax_latissimus}
          - {obstacle: humerus_shaft}
      - name: latissimus_dorsi_lower   # DAS3 lat_dorsi_5, lat_dorsi_6
        pcsa_fraction: 0.3434   # DAS3 Fmax 193 of 562 N
        origin: {body: thorax, point: [0.0928, -0.30263, 0.09153]}
        insertion: {body: humerus, point: [0.00179, -0.04147, -0.01742]}
        path:
          - {obstacle: thorax_latissimus_lower}
          - {obstacle: humerus_shaft}
  - name: biceps_brachii
    pcsa: 14.03   # sum of DAS3 Fmax 842 N (biceps_long, biceps_short) / 60 N/cm2
    # max_stress: 516.2   # strength fit, not applied (above): group elbow_flexors, 0.860 x 600 kPa
    lines:
      - name: biceps_long   # DAS3 bic_l
        # single DAS3 element. Its humerus via point is not DAS3's: DAS3's ([0.0217 0.0001 -0.0011])
        # lies 22 mm lateral and 1 mm anterior of the head centre, on the greater tubercle rather
        # than in the bicipital groove, so the long head had no flexion arm at the shoulder
        # (-2.8 mm at GH 0 against Pigeon 1996's 29 mm for both heads). Used instead: the groove
        # point at head-centre height of MoBL-ARMS (Holzbaur et al. 2005 geometry; MOBL_ARMS_41
        # BIClong-P4 [0.02378 -0.00511 0.01201], humerus frame x anterior, y up, z lateral, origin
        # at the GH centre as ours), mapped by the axis correspondence x_ours = z, y_ours = y,
        # z_ours = -x (both frames have the elbow hinge along their lateral axis; their elbow
        # centres differ by 21 mm, so the mapping is good to ~2 mm at the head)
        pcsa_fraction: 0.4121   # DAS3 Fmax 347 of 842 N
        origin: {body: scapula, point: [-0.01401, -0.00249, -0.04288]}
        insertion: {body: radius, point: [-0.00282, -0.03609, -0.01072]}
        path:
          - {obstacle: humeral_head_cuff}
          - {via: {body: humerus, point: [0.01201, -0.00511, -0.02378]}}
          - {obstacle: elbow_anterior}
          - {obstacle: radius_biceps}
      - name: biceps_short   # DAS3 bic_b_1, bic_b_2
        pcsa_fraction: 0.5879   # DAS3 Fmax 495 of 842 N
        origin: {body: scapula, point: [-0.00915, -0.00833, -0.08244]}
        insertion: {body: radius, point: [-0.00282, -0.03609, -0.01072]}
        path:
          - {obstacle: elbow_anterior}
          - {obstacle: radius_biceps}
  - name: triceps_brachii
    pcsa: 55.83   # sum of DAS3 Fmax 3350 N (triceps_long, triceps_lateral, triceps_medial) / 60 N/cm2
    # max_stress: 414.1   # strength fit, not applied (above): group elbow_extensors, 0.690 x 600 kPa
    lines:
      - name: triceps_long   # DAS3 tric_long_1, tric_long_2, tric_long_3, tric_long_4
        # DAS3 runs tric_long ulna -> scapula; reversed here
        pcsa_fraction: 0.3370   # DAS3 Fmax 1129 of 3350 N
        origin: {body: scapula, point: [-0.0254, -0.04159, -0.03171]}
        insertion: {body: ulna, point: [-0.00569, -0.03299, 0.00581]}
        path:
          - {obstacle: elbow_posterior}
      - name: triceps_lateral   # DAS3 tric_lat_1, tric_lat_2, tric_lat_3, tric_lat_4, tric_lat_5
        pcsa_fraction: 0.3415   # DAS3 Fmax 1144 of 3350 N
        origin: {body: humerus, point: [0.00815, -0.06766, 0.01084]}
        insertion: {body: ulna, point: [-0.01061, 0.0033, 0.02085]}
        path:
          - {obstacle: elbow_posterior}
      - name: triceps_medial   # DAS3 tric_med_1, tric_med_2, tric_med_3, tric_med_4, tric_med_5
        pcsa_fraction: 0.3215   # DAS3 Fmax 1077 of 3350 N
        origin: {body: humerus, point: [-0.0012, -0.17435, 0.0077]}
        insertion: {body: ulna, point: [-0.01561, -0.00771, 0.02364]}
        path:
          - {obstacle: elbow_posterior}
  - name: brachialis
    pcsa: 17.32   # sum of DAS3 Fmax 1039 N (7 elements) / 60 N/cm2
    # max_stress: 516.2   # strength fit, not applied (above): group elbow_flexors, 0.860 x 600 kPa
    lines:
      - name: brachialis   # DAS3 brachialis_1, brachialis_2, brachialis_3, brachialis_4, brachialis_5, brachialis_6, brachialis_7
        origin: {body: humerus, point: [-0.00174, -0.18291, 0.00194]}
        # tuned: insertion moved 10 mm proximally along the ulna (y -0.03939 -> -0.029). DAS3's
        # Fmax-weighted centroid of its 7 insertions lies 39 mm distal of the hinge (MoBL-ARMS:
        # 24 mm) and gave flexion arms 5-8 mm above both Pigeon et al. 1996 and Ramsay et al. 2009
        # from 30 deg on; 29 mm minimises the summed RMS difference from the two over 0-120 deg
        # (scanned 24..39 mm in 1 mm steps): 6.9 / 8.7 mm -> 3.8 / 3.5 mm
        insertion: {body: ulna, point: [-0.0187, -0.029, -0.0039]}
        path:
          - {obstacle: elbow_anterior}
  - name: brachioradialis
    pcsa: 2.73   # sum of DAS3 Fmax 164 N (brachiorad_1;brachiorad_2;brachiorad_3) / 60 N/cm2
    # max_stress: 516.2   # strength fit, not applied (above): group elbow_flexors, 0.860 x 600 kPa
    lines:
      - name: brachioradialis   # DAS3 brachiorad_1, brachiorad_2, brachiorad_3
        origin: {body: humerus, point: [0.00465, -0.21957, 0.01449]}
        insertion: {body: radius, point: [0.00812, -0.22513, -0.07037]}
        path:
          - {obstacle: elbow_brachioradialis}
  - name: pronator_teres
    pcsa: 10.85   # sum of DAS3 Fmax 651 N (pron_teres_1;pron_teres_2) / 60 N/cm2
    # max_stress: 702.1   # strength fit, not applied (above): group forearm_rotators, 1.170 x 600 kPa
    lines:
      - name: pronator_teres   # DAS3 pron_teres_1, pron_teres_2
        # origin: humeral head only (pron_teres_1; the ulnar head pron_teres_2 is 22 % of the force); insertion: centroid of both
        origin: {body: humerus, point: [-0.03769, -0.27686, 0.00635]}
        insertion: {body: radius, point: [0.0211, -0.10017, 0.00686]}
        path:
          - {obstacle: radius_pronator}
  - name: supinator
    pcsa: 13.97   # sum of DAS3 Fmax 838 N (supinator_proximal, supinator_distal) / 60 N/cm2
    # max_stress: 702.1   # strength fit, not applied (above): group forearm_rotators, 1.170 x 600 kPa
    lines:
      - name: supinator_proximal   # DAS3 supinator_3, supinator_4, supinator_5
        # DAS3 supinator_3-5 (proximal fibres)
        pcsa_fraction: 0.6671   # DAS3 Fmax 559 of 838 N
        origin: {body: ulna, point: [0.01888, -0.03785, -0.00711]}
        insertion: {body: radius, point: [0.01561, -0.04613, 0.00021]}
        path:
          - {obstacle: radius_supinator}
      - name: supinator_distal   # DAS3 supinator_1, supinator_2
        # DAS3 supinator_1-2 (distal fibres)
        pcsa_fraction: 0.3329   # DAS3 Fmax 279 of 838 N
        origin: {body: ulna, point: [0.0211, -0.06961, -0.00864]}
        insertion: {body: radius, point: [0.01843, -0.07008, 0.00615]}
        path:
          - {obstacle: radius_supinator}
  - name: anconeus
    pcsa: 6.03   # sum of DAS3 Fmax 362 N (5 elements) / 60 N/cm2
    # max_stress: 414.1   # strength fit, not applied (above): group elbow_extensors, 0.690 x 600 kPa
    lines:
      - name: anconeus   # DAS3 anconeus_1, anconeus_2, anconeus_3, anconeus_4, anconeus_5
        # no obstacle (as DAS3): its origin lies 8 mm from the hinge axis, inside any elbow cylinder
        origin: {body: humerus, point: [0.01411, -0.29587, 0.00905]}
        insertion: {body: ulna, point: [0.01095, -0.03883, 0.00666]}
