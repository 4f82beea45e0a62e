#pragma once
// Running a study's samples, a shard at a time, and merging the shards (docs/study.md).
//
// A shard K of N (0 <= K < N) runs the contiguous samples [K n / N, (K + 1) n / N) and writes
// them to OUT/shard-K-of-N.csv: written under a temporary name and renamed when complete, so a
// shard killed part way leaves no file merge would take; a rerun replaces it. Every shard also
// writes OUT/study.toml, the study file's text (merge reads its outputs and criteria from it).
// The rows are a function of (study, case, sample) only, so the merged table is byte-identical
// whatever the number of shards or threads.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "rotor/study/study_file.hpp"

namespace rotor::study {

struct Shard {
  std::size_t index = 0;  // K, 0-based
  std::size_t count = 1;  // N
};

// Parses "K/N" (0 <= K < N); InputError at `where` otherwise.
Shard parse_shard(const std::string& text, const SourceLocation& where);

// The first sample of shard `shard` of a study of `samples` samples (the end is that of the next).
std::size_t shard_begin(std::size_t samples, Shard shard);

// What one shard did, for the command's account on stdout.
struct ShardCounts {
  std::size_t samples = 0;
  std::size_t ok = 0;
  std::size_t partial = 0;  // some output missing (no such peak, unbounded, uncertain)
  std::size_t failed = 0;   // the case could not be read with the sample's values
};

// Reads the base case, checks every parameter path and output against it (InputError at the
// study file's place), then runs the shard's samples on all cores (OpenMP; blocks of samples
// in parallel, rows written in sample order: memory independent of the sample count) and writes
// the shard file into `out_dir` (created when absent). `progress` is called with the number of
// samples done after each block.
ShardCounts run_study_shard(const Study& study,
                            Shard shard,
                            const std::filesystem::path& out_dir,
                            const std::function<void(std::size_t)>& progress = {});

// The rows: "sample,status,<parameter paths>,<outputs>,note"; status "ok", "partial" (an
// output missing: the note says why) or "failed" (the case reader rejected the sample's values,
// or the analysis threw: the note holds the message); missing outputs are empty fields.

// Checks that OUT holds every shard of one study (the same N, fingerprint and sample count,
// each complete), and writes OUT/samples.csv (the shards' rows in sample order under one
// header) and OUT/summary.json (study_summary.hpp). InputError naming OUT when a shard is
// missing, incomplete or of another study.
void merge_study(const std::filesystem::path& out_dir);

}  // namespace rotor::study
