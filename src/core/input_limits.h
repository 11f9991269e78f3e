#pragma once
/// The limits a study file and the command line are held to before anything is allocated or run
/// (issue 17). Each one bounds a product of user numbers that sizes memory or work; each is set
/// generously above what a real mission needs (the committed studies stay one to four orders of
/// magnitude below every limit) and low enough that the allocation it bounds fits a workstation.
/// The reader refuses a study above one with the JSON pointer, the value and the limit (exit 2);
/// README.md ("Limits of a study") lists them.
namespace tumbledock {

/// A study file's size [bytes]: 16 MiB. The largest committed study is a few kB; a study of a
/// 10⁶-point warm-start list would still fit. Above it a parse grows to ~20× the file in memory
/// (a 200 MB file took 4.5 GB and 57 s before it was refused for its content).
inline constexpr long long kMaxStudyFileBytes = 16LL * 1024 * 1024;

/// Nesting of objects and arrays in a JSON input file. A study nests at most about six levels and a
/// report about ten; 4·10⁶ nested arrays (8 MB) parsed into 0.75 GB in seconds before the schema
/// refused them.
inline constexpr int kMaxJsonNestingDepth = 64;

/// A report.json read back (`tumbledock report`): our own output, so no limit on its content, only
/// on its kind (a regular file) and a bound that a report never reaches (1 GiB).
inline constexpr long long kMaxReportFileBytes = 1024LL * 1024 * 1024;

/// Worker threads per process (--threads). Above the hardware threads of any one node sold today
/// (2 × 128 cores × SMT 2 = 512), so every real machine can be filled; a thread count is not a
/// property of the study, so the limit is the same on every machine (not a multiple of this one's
/// cores). Beyond it the OpenMP runtime itself fails: 50,000 threads exit 1 after 2.2 GB of
/// stacks, 100,000 crash in libgomp.
inline constexpr int kMaxThreads = 1024;

/// Cases of a campaign: a montecarlo's N, a sweep grid's product of axis points. Every finished
/// case's record is kept in memory (≈ 1 kB each: 10 GB at the limit) and a case takes ≈ 0.1–1 s:
/// 10⁷ cases are days on a cluster, the largest campaign anyone would run in one study.
inline constexpr long kMaxCampaignCases = 10'000'000;

/// Entries of a Latin hypercube's permutation table: one permutation of the N cases per
/// dimension, 8 bytes each, so 10⁸ entries are 0.8 GB (10⁶ cases over 100 dimensions).
inline constexpr double kMaxLatinHypercubeEntries = 1.0e8;

/// Points of a boundary (a grid's product of coordinate points, or a Sobol/LHS design's count).
/// Each point is a root search of inner worst-case searches (minutes each); the committed boundaries
/// have 20–60 points, so 10⁵ is years of computing, never a typo that fits.
inline constexpr long kMaxBoundaryPoints = 100'000;

/// Trajectory samples kept in memory by a simulation (duration / output step): ≈ 0.4 kB each,
/// so 10⁶ samples are ≈ 0.4 GB (plus the CSV). A day at 0.1 s is 864,000 samples.
inline constexpr long kMaxTrajectorySamples = 1'000'000;

/// Control steps of one run (duration × control rate). Not memory but time: an SDRE step costs
/// ≈ 0.1 ms, so 10⁸ steps are ≈ 3 hours for one run (a week at 10 Hz is 6·10⁶).
inline constexpr double kMaxControlSteps = 1.0e8;

/// Evaluations of one worst-case search (screening + max_evaluations + local_starts ×
/// local_evaluations): every evaluation is kept in the search's history (≈ 0.5 kB) and its
/// screening sample is allocated at once, so 10⁶ are ≈ 0.5 GB. The committed searches use 10²–10⁴.
inline constexpr long kMaxSearchEvaluations = 1'000'000;

/// Simulations of a design study: (curve points + outer evaluations + 1) inner searches, each of
/// its full budget, all histories kept. 10⁷ simulations are weeks on a cluster.
inline constexpr long kMaxDesignEvaluations = 10'000'000;

/// Simulations of a probabilistic study: a reliability's samples_per_level × max_levels (and as
/// many again for its crude comparison), a sensitivity's Sobol' design N·(D + 2). Each sample's
/// inputs and outputs are held by OpenTURNS at once.
inline constexpr long kMaxProbabilisticSamples = 10'000'000;

/// A sensitivity's bootstrap work: bootstrap resamples × design points N·(D + 2), each resample
/// recomputing every index over the whole design. 10¹⁰ point-visits are minutes to hours.
inline constexpr double kMaxBootstrapWork = 1.0e10;

/// Entries of a list that each cost a whole search: the sizing table (/search/sizing/spin_max_deg_s)
/// and warm starts (/search/warm_starts).
inline constexpr long kMaxSearchListEntries = 10'000;

}  // namespace tumbledock
