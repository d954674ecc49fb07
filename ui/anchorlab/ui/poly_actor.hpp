#pragma once

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>

namespace anchorlab::ui {

/// One VTK actor with its own poly data, made once and refilled every frame, so a scene keeps
/// its actors and buffers instead of allocating new ones per frame. Unlit: points and lines get
/// exactly the colour set on the actor's property (or their point colours). Internal to the
/// scene builder; GUI thread only.
class PolyActor {
 public:
  PolyActor();

  /// Replaces the points with `positions` (anything with x(), y(), z(): Eigen vectors, metres).
  /// Cells are rebuilt by one of the use…() calls after it.
  template <typename Range>
  void setPoints(const Range& positions) {
    points_->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
    vtkIdType i = 0;
    for (const auto& p : positions) {
      points_->SetPoint(i++, p.x(), p.y(), p.z());
    }
    points_->Modified();
  }

  /// Draws every point as a vertex (clouds, particles).
  void useVertices();
  /// Draws the points as one polyline, back to the first point when `closed`.
  void usePolyline(bool closed);
  /// Draws each consecutive pair of points as a separate segment (box edges, dashes).
  void useSegments();

  /// Points held.
  vtkIdType pointCount() const { return points_->GetNumberOfPoints(); }
  /// Points held if the actor is visible, else 0.
  vtkIdType shownPointCount() const { return actor_->GetVisibility() ? pointCount() : 0; }

  /// Owned by this object; add it to a renderer to show it.
  vtkActor* actor() const { return actor_; }
  vtkPolyDataMapper* mapper() const { return mapper_; }
  vtkPolyData* data() const { return data_; }

 private:
  /// Marks the cells and data changed after a use…() call.
  void cellsChanged();

  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> verts_;
  vtkNew<vtkCellArray> lines_;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
};

}  // namespace anchorlab::ui
