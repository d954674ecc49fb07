# anchorlab configuration: every stage's parameters with their documented defaults.
# `anchorlab --config FILE` lays FILE over these; FILE may set any subset of the keys below.
# A key not listed here, or a value of another kind, is an error that names the key.

anchoring:
  # Percepts each anchor keeps (the newest included).
  history_length: 30
  # Candidate anchors shown for a percept (annotation, `bestCandidates`).
  candidate_count: 3
  # Where an anchor is expected now from its own motion (anchoring/motion_model.hpp): a
  # velocity fitted to its newest observations, carried on after it vanishes and fading, so a
  # percept is compared with where the anchor was going, not only where it was last seen. A
  # tracked anchor is also compared with the reasoner's belief; the nearer of the two counts.
  motion:
    # false: compare with the last-seen position (and the belief), as in the paper.
    enabled: true
    # Seconds of the newest observations the velocity is fitted over, and at least how many
    # observations spanning at least min_span seconds it needs.
    velocity_window: 0.3
    min_observations: 4
    min_span: 0.1
    # m/s: slower counts as standing still (centroid noise), faster is clipped.
    min_speed: 0.03
    max_speed: 1.0
    # Seconds: after the last observation the motion fades with this time constant, so an
    # anchor unseen for a long time is expected at most velocity × fade from where it vanished.
    fade: 0.5
    # A vanished anchor counts as merged into an observed anchor's segment (two touching
    # objects segmented as one) when that segment grew by this factor (sum of its box extents)
    # and holds where the vanished one is expected, within merge_margin metres. While merged it
    # is expected inside that segment.
    merge_growth: 1.25
    merge_margin: 0.02

matching:
  # The matcher in use: "default" (the trained model shipped as models/matcher/default.yml;
  # the rule-based fallback when a build ships none), "rule", or the path of a model file.
  # --matcher on the command line overrides it.
  model: default
  # The rule-based fallback matcher.
  # A pair matches when the weighted mean of its similarities exceeds the threshold.
  rule:
    weights: {class: 2.0, color: 1.0, position: 2.0, size: 1.0, time: 1.0}
    threshold: 0.8
    # false: ignore the time similarity (4 features).
    use_time: true

perception:
  # Attributes of a segment (position, box, colour) from its pixels and points.
  attributes:
    # Fewer valid 3-D points than this: no reliable geometry, no percept.
    min_points: 30
    # The box spans these quantiles of the points per axis (and 1 - it), ignoring a few
    # flying pixels; 0 takes plain min / max.
    box_quantile: 0.02
  # Organized segmentation (PCL): integral-image normals, multi-plane segmentation with
  # refinement, then Euclidean connected components over the points on no plane. Counts are
  # for qHD (960x540) and scale with the frame's pixels when scale_counts is true.
  segmentation:
    # Normals: no smoothing across depth jumps larger than this factor x depth...
    normal_max_depth_change_factor: 0.02
    # ...over a window of this many pixels.
    normal_smoothing_size: 10.0
    # Planes (table, floor, walls): at least this many inliers (the original 3000 took an
    # object's flat face for a plane in real data)...
    plane_min_inliers: 10000
    # ...neighbouring normals within this angle (degrees)...
    plane_angular_threshold_deg: 2.0
    # ...and plane offsets within this distance (metres).
    plane_distance_threshold_m: 0.016
    # Refinement grows planes over points within factor x distance threshold of them.
    plane_refine_factor: 0.89
    # Regions more curved than this are not planes.
    plane_max_curvature: 0.01
    # Normals and planes on every n-th pixel of every n-th row (1: full resolution);
    # objects are always clustered at full resolution.
    plane_decimation: 2
    # Objects: clusters of at least this many points...
    cluster_min_points: 150
    # ...whose neighbouring points are closer than this (metres).
    cluster_tolerance_m: 0.015
    # A cluster of at most this many points whose 3-D box is closer than fragment_join_m
    # (metres) to a larger cluster's is a piece of it (a thumb cut off from its palm).
    fragment_max_points: 600
    fragment_join_m: 0.01
    scale_counts: true
    # Only points inside this box (in the named target frame) become objects; frames in
    # another frame (a camera without a known pose) are not cropped. The default is the
    # simulator's table (1.2 x 0.8 m at z = 0) with a 5 cm margin, up to 0.8 m above it.
    workspace:
      frame: world
      min_m: [-0.65, -0.45, -0.02]
      max_m: [0.65, 0.45, 0.8]
    # The workspace found from the data (README "The workspace"): the largest roughly
    # horizontal plane within reach is the support; only points in the prism above it (its
    # inliers' convex hull grown by hull_margin_m, between min_height_m and max_height_m)
    # become objects. A frame without a camera pose gets the support's frame as its pose
    # (target frame "table": the support at z = 0, z up); a pose from /tf_static or
    # camera.yaml wins. With no such plane, only max_distance_m bounds the objects.
    support:
      # auto: on frames the workspace box above does not apply to; always: on every frame,
      # inside the box too; never: the box alone.
      mode: auto
      # Degrees a support's normal may tilt from up: the target frame's z with a pose...
      max_tilt_deg: 15.0
      # ...the camera's up (-y of the optical frame) without one, so a camera pitched down
      # by up to this much still finds its table.
      max_camera_pitch_deg: 60.0
      # The support's inliers span at least this area (m^2): a table, not a box's face.
      min_area_m2: 0.1
      # Nothing farther from the camera becomes an object (m): a Kinect's depth noise grows
      # with the square of the distance, and the room beyond a tabletop is not the workspace.
      max_distance_m: 1.5
      # Objects lie between these heights above the support (m); lower is the support.
      min_height_m: 0.015
      max_height_m: 0.6
      # The hull grows by this margin (m), so an object on the table's edge stays whole.
      hull_margin_m: 0.05
      # Seconds of stream time between re-estimates (every second while no plane is found).
      reestimate_s: 5.0
      # A re-estimate differing by more than this angle (degrees) or offset (m) is a moved
      # camera; after moved_confirmations such in a row the support is replaced. Smaller
      # differences keep it exactly, so positions do not jitter.
      moved_angle_deg: 3.0
      moved_offset_m: 0.02
      moved_confirmations: 2
      # The plane search runs on every n-th pixel and row (0: about 34 000 pixels) and joins
      # neighbouring normals within this angle (degrees; looser than per-frame planes, as a
      # support may be far and noisy).
      decimation: 0
      angular_threshold_deg: 4.0
  # The class of a segment (pclass, φclass) from its image patch, mask and attributes.
  classifier:
    # default (the feature classifier shipped as models/classifier/default.yml), none,
    # feature:PATH (a model saved by anchorlab train-classifier) or dnn:MODEL[,LABELS]
    # (ONNX, Caffe, TensorFlow or Darknet through OpenCV dnn, with a labels file; without
    # one, MODEL's path with .labels, .names or .txt).
    model: default
    # The shipped feature classifier answers where the chosen one fails, answers nothing or
    # answers a label outside known_labels, and stands in for a model that does not load.
    fallback: true
    # Labels the rest of the system knows, comma-separated; empty: the shipped classifier's
    # (plus a feature:PATH model's own).
    known_labels: ""
    # Input of a DNN model.
    dnn:
      # Caffe .prototxt / Darknet .cfg / TensorFlow .pbtxt; empty: beside the model.
      config: ""
      input_width: 224
      input_height: 224
      # Subtracted from each pixel (0-255); also fills the background outside the mask.
      mean: {b: 0, g: 0, r: 0}
      # Multiplies each value after the mean (1/255 = 0.00392156862745098 for [0, 1] inputs).
      scale: 1.0
      # The network takes RGB rather than BGR.
      swap_rb: false
      # auto (unless the output already sums to 1), always or never.
      softmax: auto

simulation:
  # Oracle segmentation: the simulator's true masks become percepts.
  oracle:
    # An object is a percept when at least this fraction of its silhouette is visible...
    min_visible_fraction: 0.3
    # ...and at least this many of its pixels.
    min_pixels: 40
    # Probability that the class is swapped for another class of the scenario.
    class_confusion_rate: 0.02
    # Classifier confidence ~ N(mean, sigma), clamped to [0.05, 1].
    confidence_mean: 0.9
    confidence_sigma: 0.05

training:
  # ν-SVM: ν and kernel (inter = histogram intersection, rbf, linear).
  svm_nu: 0.1
  svm_kernel: inter
  # MLP: hidden layers between the n inputs and the 2 outputs; back-propagation settings.
  mlp_hidden_layers: [10, 15]
  mlp_max_iterations: 1000
  mlp_learning_rate: 0.1
  mlp_momentum: 0.1
  # k-NN neighbours.
  knn_k: 3

reasoning:
  # The temporary world model: a DDC particle filter over the anchors (README "Reasoning").
  # false: anchoring alone (as --no-reasoning).
  enabled: true
  # "default" (models/reasoning/shell-game.pl, compiled in) or the path of a DDC model file.
  model: default
  particles: 300
  # Threads that step the particles: 0 is one per core. The beliefs are the same for every
  # count; equal particles are stepped once (README "Reasoning"), so extra threads pay only
  # when many particles differ.
  threads: 0
  # Seeds the filter's sampling: the same seed, model and input give the same beliefs.
  seed: 1
  # Resample when the effective sample size falls under this fraction of the particles.
  resample_below: 0.5
  # Anchors kept hidden at once: past this, the one hidden longest is let go (it stays in the
  # world model, lost, for the matcher to re-acquire). Each hidden anchor multiplies the
  # hypotheses the particles must tell apart, so this bounds the reasoner's time per frame.
  max_hidden: 4
  # Distinct particles kept at once: past this, the particles are resampled to this many draws,
  # which keeps every hypothesis of weight 1 / max_distinct or more. Each distinct particle
  # costs one step of the model, so this bounds the time per frame; 0 is no bound.
  max_distinct: 32
  # A tracked anchor's position similarity to a percept: "particles" (weight-averaged
  # exp(-L2) over its particles, so a belief with two modes matches at either) or "mean"
  # (exp(-L2) to the particles' mean, the paper's feedback).
  position_similarity: particles
  # A tracked anchor's time similarity counts from "observation" (the last time it was seen)
  # or from "belief" (the reasoner's last update of it, that is, the frame before).
  tracked_time: observation

replay:
  # GUI playback speed relative to stream time (0 = as fast as possible).
  speed: 1.0
