#pragma once
/// The coanalyze job of `partsynth serve` (docs/API.md "Co-analysis"): the co-analysis stage
/// (thesis §4.2: features → segmentation → clustering → optional refinement) over the served
/// database on the job thread, reporting a step at a time, then every shape's labels written in
/// one transaction.
#include "partsynth/coanalysis/coanalyze.h"
#include "server/job_runner.h"
#include "server/server.h"

namespace partsynth::server {

/// Run the stage with `options` on a new connection to the database — coanalyze_database, the
/// same call as `partsynth coanalyze` — with its steps forwarded to the job's progress:
/// features (0.05–0.4, per shape), segmentation (0.4–0.6, per shape), clustering (0.6),
/// refinement (0.7–0.9, per shape and round), writing the labels (0.9), a summary at 1.
/// A cancel (checked between the steps, last just before the commit) or any failure leaves the
/// database as it was: the whole job is one transaction. On success the labels are
/// "label0".."label{k-1}" (or the stored names they overlap most with options.keep_names) and the
/// collection state is told that the shapes changed (the /api/collection answer is rebuilt
/// with the new labels; a stored parameterization becomes stale).
/// @throws JobCancelled, UsageError / InputError as the stage's steps, StoreError.
void run_coanalysis_job(ServerState& state, const CoanalysisOptions& options,
                        JobProgress& progress);

}  // namespace partsynth::server
