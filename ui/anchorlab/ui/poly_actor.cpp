#include <vtkProperty.h>

#include <anchorlab/ui/poly_actor.hpp>

namespace anchorlab::ui {

PolyActor::PolyActor() {
  data_->SetPoints(points_);
  data_->SetVerts(verts_);
  data_->SetLines(lines_);
  mapper_->SetInputData(data_);
  mapper_->ScalarVisibilityOff();
  actor_->SetMapper(mapper_);
  // Points and lines carry no normals to light, and a view's palette colour must reach the
  // screen unchanged.
  actor_->GetProperty()->LightingOff();
}

void PolyActor::useVertices() {
  verts_->Reset();
  lines_->Reset();
  const vtkIdType n = pointCount();
  // One poly-vertex cell for all points: one cell header instead of one per point.
  if (n > 0) {
    verts_->InsertNextCell(n);
    for (vtkIdType i = 0; i < n; ++i) {
      verts_->InsertCellPoint(i);
    }
  }
  cellsChanged();
}

void PolyActor::usePolyline(bool closed) {
  verts_->Reset();
  lines_->Reset();
  const vtkIdType n = pointCount();
  if (n >= 2) {
    lines_->InsertNextCell(closed ? n + 1 : n);
    for (vtkIdType i = 0; i < n; ++i) {
      lines_->InsertCellPoint(i);
    }
    if (closed) {
      lines_->InsertCellPoint(0);
    }
  }
  cellsChanged();
}

void PolyActor::useSegments() {
  verts_->Reset();
  lines_->Reset();
  for (vtkIdType i = 0; i + 1 < pointCount(); i += 2) {
    lines_->InsertNextCell(2);
    lines_->InsertCellPoint(i);
    lines_->InsertCellPoint(i + 1);
  }
  cellsChanged();
}

void PolyActor::cellsChanged() {
  verts_->Modified();
  lines_->Modified();
  data_->Modified();
}

}  // namespace anchorlab::ui
