#pragma once

#include <anchorlab/pipeline/snapshot.hpp>

#include <Eigen/Core>

class vtkCamera;

namespace anchorlab::ui {

/// Where the 3-D view looks for `snapshot`: the mean of its anchors that are not lost, else the
/// centre of its table, else the origin (also for a null snapshot). Target frame, metres.
Eigen::Vector3d sceneCentre(const pipeline::Snapshot* snapshot);

/// Points `camera` at sceneCentre(snapshot): from the direction of the snapshot's sensor
/// (FrameView::camera_to_target), nearer than the sensor, with its field of view, when it has a
/// view; else from in front of and above the centre (z up). Leaves the clipping range to the
/// renderer's owner.
void placeCamera(vtkCamera& camera, const pipeline::Snapshot* snapshot);

}  // namespace anchorlab::ui
