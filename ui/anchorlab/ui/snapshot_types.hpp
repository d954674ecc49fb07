#pragma once

#include <memory>
#include <vector>

#include <QMetaType>

#include <anchorlab/anchoring/anchoring_event.hpp>
#include <anchorlab/pipeline/annotation_session.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::ui {

/// A frame's snapshot as every view receives it: immutable, shared between threads.
using SnapshotPtr = std::shared_ptr<const pipeline::Snapshot>;
/// The best anchors for a percept, best score first, as the annotation panel shows them.
using CandidateList = std::vector<anchoring::Candidate>;
/// Decisions and labels of the annotation session.
using AnnotationCounts = pipeline::AnnotationSession::Counts;

/// Registers `SnapshotPtr`, `CandidateList` and `AnnotationCounts` for queued connections. Call
/// once before connecting across threads; further calls do nothing. Thread-safe.
void registerSnapshotMetaType();

}  // namespace anchorlab::ui

/// Snapshots and annotation results cross from the worker thread to the GUI thread; queued
/// connections need the types known to Qt's meta-type system.
Q_DECLARE_METATYPE(std::shared_ptr<const anchorlab::pipeline::Snapshot>)
Q_DECLARE_METATYPE(anchorlab::ui::CandidateList)
Q_DECLARE_METATYPE(anchorlab::ui::AnnotationCounts)
