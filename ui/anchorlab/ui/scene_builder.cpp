#include <algorithm>
#include <cmath>
#include <map>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/poly_actor.hpp>
#include <anchorlab/ui/scene_builder.hpp>
#include <anchorlab/ui/scene_camera.hpp>

namespace anchorlab::ui {

namespace {

using anchoring::AnchorState;

constexpr double kBackgroundRgb[3] = {0.11, 0.12, 0.14};
constexpr double kTableRgb[3] = {0.75, 0.75, 0.72};
/// The workspace found from the data: a thin amber wireframe, distinct from anchors and table.
constexpr double kWorkspaceRgb[3] = {0.95, 0.70, 0.25};
constexpr double kCloudPointSizePx = 3.0;
constexpr double kParticlePointSizePx = 5.0;
constexpr double kTrailLineWidthPx = 2.0;
constexpr double kObservedBoxLineWidthPx = 2.5;
constexpr double kTrackedBoxLineWidthPx = 1.5;
constexpr double kHighlightedBoxLineWidthPx = 5.0;
constexpr double kTrackedBoxOpacity = 0.6;
/// Dashes per box edge for tracked anchors; OpenGL2 VTK has no line stipple, so a dashed box
/// is drawn as short segments.
constexpr int kTrackedDashesPerEdge = 5;
/// Labels float this far above the box top, metres.
constexpr double kLabelLift_m = 0.02;
constexpr int kLabelFontSizePx = 14;
/// Labels of boxes nearer than this in x–y share a place and stack, metres; a row of the stack
/// is this high on screen, pixels.
constexpr double kLabelClearance_m = 0.06;
constexpr int kLabelRowPx = 20;

/// The edges of the workspace prism as point pairs: its base and top rings and the uprights.
std::vector<Eigen::Vector3d> prismEdges(const pipeline::WorkspacePrism& prism) {
  std::vector<Eigen::Vector3d> edges;
  const std::size_t n = std::min(prism.base.size(), prism.top.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    edges.insert(edges.end(), {prism.base[i], prism.base[next], prism.top[i], prism.top[next],
                               prism.base[i], prism.top[i]});
  }
  return edges;
}

std::array<double, 3> rgbOf(const QColor& color) {
  return {color.redF(), color.greenF(), color.blueF()};
}

/// The 12 edges of the axis-aligned box around `centre`, each cut into `dashes` segments with
/// gaps between them (1: solid), as point pairs.
std::vector<Eigen::Vector3d> boxEdgeSegments(const Eigen::Vector3d& centre,
                                             const Eigen::Vector3d& size, int dashes) {
  const Eigen::Vector3d half = size / 2.0;
  auto corner = [&](int i) {
    return Eigen::Vector3d(centre.x() + ((i & 1) ? half.x() : -half.x()),
                           centre.y() + ((i & 2) ? half.y() : -half.y()),
                           centre.z() + ((i & 4) ? half.z() : -half.z()));
  };
  std::vector<Eigen::Vector3d> segments;
  // Corners i and j share an edge when their indices differ in exactly one bit.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) {
        continue;
      }
      const Eigen::Vector3d a = corner(i);
      const Eigen::Vector3d b = corner(i | bit);
      // A dash covers 60 % of its share of the edge, so dashes never touch.
      const double dash = dashes == 1 ? 1.0 : 0.6;
      for (int d = 0; d < dashes; ++d) {
        const double start = static_cast<double>(d) / dashes;
        const double end = start + dash / dashes;
        segments.push_back(a + (b - a) * start);
        segments.push_back(a + (b - a) * end);
      }
    }
  }
  return segments;
}

/// Everything drawn for one anchor.
struct AnchorActors {
  PolyActor box;
  vtkNew<vtkBillboardTextActor3D> label;
  PolyActor particles;
  PolyActor trail;
  AnchorState state = AnchorState::kObserved;
  std::array<double, 3> color{};
  /// Centre of the box's top face, target frame, metres.
  Eigen::Vector3d top = Eigen::Vector3d::Zero();
};

}  // namespace

struct SceneBuilder::Impl {
  Impl() {
    renderer->SetBackground(kBackgroundRgb[0], kBackgroundRgb[1], kBackgroundRgb[2]);
    cloud.mapper()->ScalarVisibilityOn();
    cloud.mapper()->SetScalarModeToUsePointData();
    cloud.mapper()->SetColorModeToDirectScalars();
    cloud_rgb->SetNumberOfComponents(3);
    cloud_rgb->SetName("rgb");
    cloud.data()->GetPointData()->SetScalars(cloud_rgb);
    cloud.actor()->GetProperty()->SetPointSize(kCloudPointSizePx);
    table.actor()->GetProperty()->SetColor(kTableRgb[0], kTableRgb[1], kTableRgb[2]);
    table.actor()->GetProperty()->SetLineWidth(2.0);
    renderer->AddActor(cloud.actor());
    renderer->AddActor(table.actor());
    workspace.actor()->GetProperty()->SetColor(kWorkspaceRgb[0], kWorkspaceRgb[1],
                                               kWorkspaceRgb[2]);
    workspace.actor()->GetProperty()->SetLineWidth(1.0);
    renderer->AddActor(workspace.actor());
  }

  ~Impl() {
    for (auto& [id, actors] : anchors) {
      removeActors(*actors);
    }
  }

  void updateCloud(const std::shared_ptr<const pipeline::FrameView>& view) {
    // A frozen stream re-renders the same view: keep the cloud built for it.
    if (view != shown_view) {
      shown_view = view;
      if (view) {
        cloud.setPoints(view->cloud_points);
        // A source without colours (or with a mismatched count) still shows its geometry.
        const bool coloured = view->cloud_rgb.size() == view->cloud_points.size();
        static constexpr std::array<std::uint8_t, 3> kGrey = {160, 160, 160};
        cloud_rgb->SetNumberOfTuples(static_cast<vtkIdType>(view->cloud_points.size()));
        for (std::size_t i = 0; i < view->cloud_points.size(); ++i) {
          cloud_rgb->SetTypedTuple(static_cast<vtkIdType>(i),
                                   coloured ? view->cloud_rgb[i].data() : kGrey.data());
        }
        cloud_rgb->Modified();
        std::vector<Eigen::Vector3d> corners;
        for (const Eigen::Vector2d& xy : view->table_xy) {
          corners.emplace_back(xy.x(), xy.y(), 0.0);
        }
        table.setPoints(corners);
        workspace.setPoints(view->workspace ? prismEdges(*view->workspace)
                                            : std::vector<Eigen::Vector3d>{});
      } else {
        cloud.setPoints(std::vector<Eigen::Vector3f>{});
        cloud_rgb->SetNumberOfTuples(0);
        table.setPoints(std::vector<Eigen::Vector3d>{});
        workspace.setPoints(std::vector<Eigen::Vector3d>{});
      }
      cloud.useVertices();
      table.usePolyline(true);
      workspace.useSegments();
    }
    workspace.actor()->SetVisibility(workspace.pointCount() >= 2);
    cloud.actor()->SetVisibility(options.show_cloud && cloud.pointCount() > 0);
    table.actor()->SetVisibility(table.pointCount() >= 2);
  }

  AnchorActors& actorsFor(const std::string& id) {
    std::unique_ptr<AnchorActors>& slot = anchors[id];
    if (!slot) {
      slot = std::make_unique<AnchorActors>();
      AnchorActors& a = *slot;
      a.color = rgbOf(anchorColor(id));
      a.label->SetInput(id.c_str());
      vtkTextProperty* text = a.label->GetTextProperty();
      text->SetFontSize(kLabelFontSizePx);
      text->SetColor(1.0, 1.0, 1.0);
      text->SetBackgroundColor(a.color[0], a.color[1], a.color[2]);
      text->SetBackgroundOpacity(0.85);
      text->SetJustificationToCentered();
      text->SetVerticalJustificationToBottom();
      a.particles.actor()->GetProperty()->SetColor(a.color.data());
      a.particles.actor()->GetProperty()->SetPointSize(kParticlePointSizePx);
      a.trail.actor()->GetProperty()->SetColor(a.color.data());
      a.trail.actor()->GetProperty()->SetLineWidth(kTrailLineWidthPx);
      a.trail.actor()->GetProperty()->SetOpacity(0.8);
      renderer->AddActor(a.box.actor());
      renderer->AddActor(a.label);
      renderer->AddActor(a.particles.actor());
      renderer->AddActor(a.trail.actor());
    }
    return *slot;
  }

  void removeActors(AnchorActors& a) {
    renderer->RemoveActor(a.box.actor());
    renderer->RemoveActor(a.label);
    renderer->RemoveActor(a.particles.actor());
    renderer->RemoveActor(a.trail.actor());
  }

  void updateAnchor(const pipeline::AnchorSummary& anchor, const AnchorTrails& trails) {
    AnchorActors& a = actorsFor(anchor.id);
    a.state = anchor.state;
    const int dashes = anchor.state == AnchorState::kTracked ? kTrackedDashesPerEdge : 1;
    a.box.setPoints(boxEdgeSegments(anchor.position_m, anchor.size_m, dashes));
    a.box.useSegments();
    applyBoxStyle(anchor.id, a);
    a.top = anchor.position_m + Eigen::Vector3d(0, 0, anchor.size_m.z() / 2);

    std::vector<Eigen::Vector3d> particles;
    if (anchor.state == AnchorState::kTracked && anchor.belief) {
      for (const anchoring::WeightedPosition& p : anchor.belief->particles) {
        particles.push_back(p.position_m);
      }
    }
    a.particles.setPoints(particles);
    a.particles.useVertices();
    a.trail.setPoints(trails.trail(anchor.id));
    a.trail.usePolyline(false);
    applyVisibility(a);
  }

  void applyBoxStyle(const std::string& id, AnchorActors& a) const {
    vtkProperty* box = a.box.actor()->GetProperty();
    if (!highlighted.empty() && id == highlighted) {
      const QColor base = QColor::fromRgbF(a.color[0], a.color[1], a.color[2]);
      box->SetColor(rgbOf(base.lighter(150)).data());
      box->SetLineWidth(kHighlightedBoxLineWidthPx);
      box->SetOpacity(1.0);
    } else if (a.state == AnchorState::kTracked) {
      box->SetColor(a.color.data());
      box->SetLineWidth(kTrackedBoxLineWidthPx);
      box->SetOpacity(kTrackedBoxOpacity);
    } else {
      box->SetColor(a.color.data());
      box->SetLineWidth(kObservedBoxLineWidthPx);
      box->SetOpacity(1.0);
    }
  }

  void applyVisibility(AnchorActors& a) const {
    a.particles.actor()->SetVisibility(options.show_particles && a.particles.pointCount() > 0);
    a.trail.actor()->SetVisibility(options.show_trails && a.trail.pointCount() >= 2);
  }

  const AnchorActors* find(const std::string& id) const {
    const auto it = anchors.find(id);
    return it == anchors.end() ? nullptr : it->second.get();
  }

  /// Places each label above its box, or above every box standing over it: a block hidden
  /// under a cup would otherwise have its label inside the cup, behind the cup's points. Labels
  /// that end up at one place stack a row apart: observed anchors' first, then tracked ones.
  void placeLabels() {
    std::vector<AnchorActors*> order;
    for (const AnchorState state : {AnchorState::kObserved, AnchorState::kTracked}) {
      for (auto& [id, actors] : anchors) {
        if (actors->state == state) {
          order.push_back(actors.get());
        }
      }
    }
    auto near = [](const AnchorActors* a, const AnchorActors* b) {
      return (a->top - b->top).head<2>().norm() < kLabelClearance_m;
    };
    for (std::size_t i = 0; i < order.size(); ++i) {
      AnchorActors* a = order[i];
      double z = a->top.z();
      for (const AnchorActors* b : order) {
        if (near(a, b)) {
          z = std::max(z, b->top.z());
        }
      }
      const auto below = std::count_if(order.begin(), order.begin() + static_cast<long>(i),
                                       [&](const AnchorActors* b) { return near(a, b); });
      a->label->SetPosition(a->top.x(), a->top.y(), z + kLabelLift_m);
      a->label->SetDisplayOffset(0, static_cast<int>(below) * kLabelRowPx);
    }
  }

  vtkNew<vtkRenderer> renderer;
  PolyActor cloud;
  vtkNew<vtkUnsignedCharArray> cloud_rgb;
  PolyActor table;
  PolyActor workspace;
  std::map<std::string, std::unique_ptr<AnchorActors>> anchors;
  std::shared_ptr<const pipeline::FrameView> shown_view;
  Options options;
  std::string highlighted;
};

SceneBuilder::SceneBuilder() : impl_(std::make_unique<Impl>()) {}

SceneBuilder::~SceneBuilder() = default;

void SceneBuilder::update(const pipeline::Snapshot& snapshot, const AnchorTrails& trails) {
  impl_->updateCloud(snapshot.view);
  std::map<std::string, std::unique_ptr<AnchorActors>> previous;
  previous.swap(impl_->anchors);
  for (const pipeline::AnchorSummary& anchor : snapshot.anchors) {
    if (anchor.state == AnchorState::kLost) {
      continue;
    }
    auto it = previous.find(anchor.id);
    if (it != previous.end()) {
      impl_->anchors[anchor.id] = std::move(it->second);
      previous.erase(it);
    }
    impl_->updateAnchor(anchor, trails);
  }
  for (auto& [id, actors] : previous) {
    impl_->removeActors(*actors);
  }
  impl_->placeLabels();
  impl_->renderer->ResetCameraClippingRange();
}

void SceneBuilder::setHighlightedAnchor(const std::string& anchor_id) {
  impl_->highlighted = anchor_id;
  for (auto& [id, actors] : impl_->anchors) {
    impl_->applyBoxStyle(id, *actors);
  }
}

void SceneBuilder::setOptions(const Options& options) {
  impl_->options = options;
  impl_->cloud.actor()->SetVisibility(options.show_cloud && impl_->cloud.pointCount() > 0);
  for (auto& [id, actors] : impl_->anchors) {
    impl_->applyVisibility(*actors);
  }
}

const SceneBuilder::Options& SceneBuilder::options() const {
  return impl_->options;
}

std::size_t SceneBuilder::cloudPointCount() const {
  return static_cast<std::size_t>(impl_->cloud.shownPointCount());
}

std::size_t SceneBuilder::particlePointCount(const std::string& anchor_id) const {
  const AnchorActors* a = impl_->find(anchor_id);
  return a ? static_cast<std::size_t>(a->particles.shownPointCount()) : 0;
}

std::size_t SceneBuilder::boxCount() const {
  return impl_->anchors.size();
}

std::vector<std::string> SceneBuilder::labelTexts() const {
  std::vector<std::string> texts;
  for (const auto& [id, actors] : impl_->anchors) {
    texts.emplace_back(actors->label->GetInput());
  }
  std::sort(texts.begin(), texts.end());
  return texts;
}

std::array<double, 3> SceneBuilder::anchorColorRgb(const std::string& anchor_id) const {
  const AnchorActors* a = impl_->find(anchor_id);
  if (!a) {
    return {-1.0, -1.0, -1.0};
  }
  std::array<double, 3> rgb{};
  a->box.actor()->GetProperty()->GetColor(rgb.data());
  return rgb;
}

std::size_t SceneBuilder::trailPointCount(const std::string& anchor_id) const {
  const AnchorActors* a = impl_->find(anchor_id);
  return a ? static_cast<std::size_t>(a->trail.shownPointCount()) : 0;
}

vtkRenderer* SceneBuilder::renderer() const {
  return impl_->renderer;
}

void SceneBuilder::resetCamera(const pipeline::Snapshot* snapshot) {
  placeCamera(*impl_->renderer->GetActiveCamera(), snapshot);
  impl_->renderer->ResetCameraClippingRange();
}

}  // namespace anchorlab::ui
