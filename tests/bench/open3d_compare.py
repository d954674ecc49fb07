#!/usr/bin/python3
"""Open3D beside anchorlab's perception on the same frames (issue 4).

Runs what an Open3D user writes first -- the valid points inside the workspace, a voxel grid,
segment_plane (RANSAC), cluster_dbscan -- on the shell-game frames that
`anchorlab_perception_bench --export DIR` wrote, scores the segments against the simulator's
truth with anchorlab's rules (eval-perception --help), and prints time and quality beside the
figures the benchmark measured for anchorlab's organized pipeline and the PCL voxel / RANSAC /
k-d tree one on those frames (DIR/ours.json).

Needs Debian's python3-open3d (apt install python3-open3d). Usage:
  build/tests/bench/anchorlab_perception_bench --export /tmp/frames
  /usr/bin/python3 tests/bench/open3d_compare.py /tmp/frames
"""
import argparse
import json
import os
import sys
import time

# One core, as the C++ benchmark: Open3D's voxel grid and DBSCAN run on OpenMP threads.
os.environ.setdefault("OMP_NUM_THREADS", "1")

try:
    import numpy as np
    import open3d as o3d
    import yaml
except ImportError as error:  # one clear line, not a traceback
    sys.exit(f"open3d_compare.py: {error.name} is missing: apt install python3-open3d python3-yaml")

MIN_VISIBLE, MIN_SHARE, MIN_IOU = 0.7, 0.1, 0.7


def camera_to_world(sequence_dir):
    with open(os.path.join(sequence_dir, "camera.yaml")) as stream:
        camera = yaml.safe_load(stream)
    return np.array(camera["camera_to_target"]["matrix"], dtype=float)


def segment(points, transform, truth, voxel, iterations):
    """Pixel index lists of the clusters, and seconds taken."""
    start = time.perf_counter()
    valid = np.isfinite(points[:, 2])
    world = points @ transform[:3, :3].T + transform[:3, 3]
    low, high = np.array(truth["workspace_min_m"]), np.array(truth["workspace_max_m"])
    inside = valid & np.all((world >= low) & (world <= high), axis=1)
    pixels = np.flatnonzero(inside)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points[pixels].astype(np.float64)))
    down, _, traces = cloud.voxel_down_sample_and_trace(
        voxel, cloud.get_min_bound(), cloud.get_max_bound(), False)
    _, inliers = down.segment_plane(truth["plane_distance_m"], 3, iterations)
    keep = np.ones(len(down.points), dtype=bool)
    keep[inliers] = False
    kept = np.flatnonzero(keep)
    objects = down.select_by_index(kept.tolist())
    labels = np.array(objects.cluster_dbscan(eps=truth["cluster_tolerance_m"], min_points=4))
    lists = {}
    for voxel_index, label in zip(kept, labels):
        if label >= 0:
            lists.setdefault(label, []).extend(pixels[np.asarray(traces[voxel_index])].tolist())
    seconds = time.perf_counter() - start
    return [np.array(l) for l in lists.values() if len(l) >= 60], seconds


def score(segments, instance, valid, truth_frame):
    """(expected, found, merged, iou_sum) with eval-perception's rules."""
    ids = instance.ravel()
    objects = len(truth_frame["object_ids"])
    object_pixels = np.bincount(ids[valid], minlength=objects + 1)[1:objects + 1]
    overlap = np.zeros((len(segments), objects))
    for s, pixels in enumerate(segments):
        counts = np.bincount(ids[pixels], minlength=objects + 1)
        overlap[s] = counts[1:objects + 1]
    held = overlap >= MIN_SHARE * object_pixels[None, :]
    held &= object_pixels[None, :] > 0
    merged = int(np.sum(held.sum(axis=1) >= 2))
    expected = found = 0
    iou_sum = 0.0
    for o in range(objects):
        if object_pixels[o] == 0 or truth_frame["visible_fraction"][o] < MIN_VISIBLE:
            continue
        expected += 1
        holders = np.flatnonzero(held[:, o])
        if len(holders) == 1:
            s = holders[0]
            iou = overlap[s, o] / (object_pixels[o] + len(segments[s]) - overlap[s, o])
            if iou >= MIN_IOU:
                found += 1
                iou_sum += iou
    return expected, found, merged, iou_sum


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("frames", help="the directory anchorlab_perception_bench --export wrote")
    parser.add_argument("--voxel", type=float, default=0.005, help="voxel size, m (0.005)")
    parser.add_argument("--iterations", type=int, default=200, help="RANSAC iterations (200)")
    args = parser.parse_args()
    ours_path = os.path.join(args.frames, "ours.json")
    if not os.path.exists(ours_path):
        sys.exit(f"open3d_compare.py: {ours_path}: missing; run anchorlab_perception_bench "
                 "--export first")
    with open(ours_path) as stream:
        ours = json.load(stream)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    print(f"{'stream':<6} {'pipeline':<30} {'ms/frame':>9} {'found':>7} {'IoU':>6} {'merged':>6}")
    for preset in ("sd", "qhd"):
        directory = os.path.join(args.frames, preset)
        with open(os.path.join(directory, "truth.json")) as stream:
            truth = json.load(stream)
        transform = camera_to_world(directory)
        total_seconds, expected, found, merged, iou_sum = 0.0, 0, 0, 0, 0.0
        for index, truth_frame in enumerate(truth["frames"]):
            name = os.path.join(directory, f"frame_{index:06d}")
            cloud = o3d.io.read_point_cloud(name + ".pcd", remove_nan_points=False,
                                            remove_infinite_points=False)
            points = np.asarray(cloud.points)
            instance = np.asarray(o3d.io.read_image(name + "_instance.png"))
            segments, seconds = segment(points, transform, truth, args.voxel, args.iterations)
            e, f, m, i = score(segments, instance, np.isfinite(points[:, 2]), truth_frame)
            total_seconds += seconds
            expected, found, merged, iou_sum = expected + e, found + f, merged + m, iou_sum + i
        frames = len(truth["frames"])
        for key, label in (("organized", "anchorlab organized (PCL)"),
                           ("naive", "PCL voxel/RANSAC/k-d tree")):
            figures = ours.get(f"{key}/{preset}")
            if figures:
                print(f"{preset:<6} {label:<30} {figures['total_ms']:9.2f} "
                      f"{100 * figures['found_fraction']:6.1f}% {figures['mean_iou']:6.3f} "
                      f"{figures['merged']:6d}")
        print(f"{preset:<6} {'Open3D voxel/plane/DBSCAN':<30} {1000 * total_seconds / frames:9.2f} "
              f"{100 * found / max(expected, 1):6.1f}% {iou_sum / max(found, 1):6.3f} {merged:6d}")
    print("anchorlab times include attributes and classification; Open3D's only segmentation.")


if __name__ == "__main__":
    main()
