//! Batch jobs: certified DKP solves for many joint positions, in parallel, resumable after a
//! crash, shardable across machines, and mergeable (see `docs/batch.md`).
//!
//! - [`input`]: reading CSV / JSON-lines inputs, per-row errors;
//! - [`record`]: the row files, manifest and summaries (sorted by row, free of timing);
//! - [`run`]: the parallel runner ([`run_batch`]);
//! - [`merge`]: joining shard folders ([`merge_batches`]).

pub mod input;
pub mod merge;
pub mod record;
pub mod run;

pub use input::{read_points, BatchPoint};
pub use merge::{check_certificate, merge_batches, MergeError, MergeReport};
pub use record::{Manifest, OmResult, RowRecord};
pub use run::{parse_shard, run_batch, solve_row, BatchConfig, BatchReport};
