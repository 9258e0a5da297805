#pragma once

// ppfc-sim merge: the folders of one study's shards (sweep/study.hpp) into
// one folder: trials.csv sorted by trial, summary.json, and sweep.json with
// the study and the shards the folder holds. Every folder is read and checked
// before anything is written. Refused with ppfc::Error: a folder that is not a
// sweep folder, folders of different studies, a shard given twice, a row that
// is not of its folder's shards, a trial that differs between folders (timing
// columns aside), and, unless partial, a shard missing or a shard that did
// not finish; --out may be a merged folder again, never a sweep's own folder.
// Each folder is read under its read lock (common/folder_lock.hpp): one that
// a sweep still writes is refused, naming the process to wait for.

#include <string>
#include <vector>

#include "sweep/study.hpp"

namespace ppfc::app {

struct MergeOutcome {
  Study study;
  std::vector<int> shards;          // those the merged folder holds
  std::vector<int> missing_shards;  // of the study's
  std::vector<int> missing_trials;  // every trial of the study the merged folder lacks
  int trials = 0;                   // rows merged
  std::string missing;              // what is missing, in words; "" when complete
};

// with partial, merges what is there, and summary.json's "missing" lists the
// shards and trials it lacks (empty lists when complete)
MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir,
                          bool partial = false);

}  // namespace ppfc::app
