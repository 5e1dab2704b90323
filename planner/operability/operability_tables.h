// The tables of an operability study (docs/operability.md), built from the case files of one
// folder (a whole run) or of several (the shards of one study, `liftplan merge`): the same cases
// give the same bytes, whichever folders they came from.
// - operability.json: {"scene", "study", "study_sha256", "criteria", "cells": [{"step",
//   "heading_deg", "hs_m", "tp_s", "result" (GO, NO-GO or NO RESULT when a seed's time domain
//   stopped), "governing", "utilisation", "worst_seed", "criteria": {NAME: utilisation}}],
//   "limiting_hs": [{"step", "heading_deg", "tp_s", "hs_m"}]}: the seeds of a cell combined by
//   the worst (each criterion's largest; the cell's governing criterion and utilisation those of
//   its worst seed). The limiting Hs of a Tp is the largest Hs of the grid at and below which
//   every cell is GO (null when the smallest is not).
// - operability.csv: one row per cell, the same columns.
// - operability.html: one heatmap per step and heading (Hs against Tp, coloured by utilisation,
//   the 1.0 contour drawn) and the limiting Hs per Tp.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "planner/base/outcome.h"
#include "planner/operability/operability_files.h"

namespace liftplan {

// Reads study.json and every case file in `dirs` and writes the three tables into `out_dir`.
// Refuses (exit 2, nothing written) folders of different scenes or studies, case files of
// another study, a case missing from all of them (listed), and a case found twice with
// different contents. Its messages and exit code go to `outcome`: 0, or 3 after writing the
// tables when a case has no result.
void WriteOperabilityTables(const std::vector<std::string>& dirs, const std::string& out_dir,
                            Outcome& outcome);

// The tables' texts from a study and one result per case (index order).
struct OperabilityTables {
  std::string json, csv, html;
};
OperabilityTables MakeOperabilityTables(const StudyInfo& info,
                                        const std::vector<CaseResult>& cases);

}  // namespace liftplan
