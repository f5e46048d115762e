#include "bench/report/tables_markdown.h"

#include <optional>
#include <sstream>
#include <utility>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/plugins.h"
#include "bench/io/format.h"
#include "bench/metrics/metric_table.h"
#include "bench/runner/provenance.h"
#include "bench/version.h"

namespace eodbench {
namespace {

// Three decimals (or `digits`), "—" for an empty value.
std::string Cell(const std::optional<double>& value, int digits = 3) {
  return value ? FormatFixed(*value, digits) : "—";
}

// The name of a controller in the tables: the catalog's label for a law of the paper, else its
// CLI name.
std::string Label(const std::string& controller) {
  const LawEntry* entry = FindInCatalog(controller);
  return entry != nullptr && entry->paper != PaperRole::kNone ? entry->Label() : controller;
}

// "a / b / c" of one metric over the three joints.
std::string PerJoint(const TableRun& run, Metric metric, int digits) {
  std::string cell;
  for (int j = 0; j < kJoints; ++j) {
    cell += (j ? " / " : "") + Cell(MetricValue(metric, run.joints[j]), digits);
  }
  return cell;
}

std::string Verdict(const std::optional<bool>& holds) {
  if (!holds) return "n/a";
  return *holds ? "holds" : "does not hold";
}

void MainTable(std::ostringstream& md, const Tables& tables, size_t s) {
  const PaperExperiment* paper = tables.paper.Find(tables.papers[s]);
  if (paper != nullptr) {
    md << "Beside the paper's " << tables.papers[s] << ": Table " << paper->table_settling
       << " (settling) and Table " << paper->table_errors << " (RMSE, IAE).\n\n";
  }
  md << "| controller";
  for (const PaperColumn& column : kPaperColumns) {
    for (int j = 1; j <= kJoints; ++j) md << " | " << MetricInfoOf(column.metric).name << " q" << j;
  }
  md << " |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t c = 0; c < tables.controllers.size(); ++c) {
    const TableRun& run = tables.Run(s, c);
    md << "| " << Label(run.controller);
    for (const PaperColumn& column : kPaperColumns) {
      for (int j = 0; j < kJoints; ++j) {
        std::string cell = run.status == RunStatus::kOk
                               ? "**" + Cell(MetricValue(column.metric, run.joints[j])) + "**"
                               : "diverged";
        if (paper != nullptr) {
          const auto& table = paper->*column.table;
          if (const auto it = table.find(run.controller); it != table.end()) {
            cell += " (" + Cell(it->second[j]) + ")";
          }
        }
        md << " | " << cell;
      }
    }
    md << " |\n";
  }
}

// The precision suite's headline: settling, steady RMSE and limit cycle, which separate
// controllers that the slew limit of the paper's experiments makes look alike.
void PrecisionTable(std::ostringstream& md, const Tables& tables, size_t s) {
  // Each metric with its digits.
  constexpr std::pair<Metric, int> kColumns[] = {
      {Metric::kSettlingTime, 3}, {Metric::kSteadyRmse, 4}, {Metric::kLimitCycle, 4}};
  md << "| controller";
  for (const auto& [metric, digits] : kColumns) {
    md << " | " << MetricInfoOf(metric).name << " (" << MetricInfoOf(metric).unit << ")";
  }
  md << " |\n|---|---|---|---|\n";
  for (size_t c = 0; c < tables.controllers.size(); ++c) {
    const TableRun& run = tables.Run(s, c);
    md << "| " << Label(run.controller);
    for (const auto& [metric, digits] : kColumns) {
      md << " | " << (run.status == RunStatus::kOk ? PerJoint(run, metric, digits) : "diverged");
    }
    md << " |\n";
  }
}

// One row per controller x pulse: how far the knock pushed the joint and how long it took to
// come back within the recovery band.
void KnocksTable(std::ostringstream& md, const Tables& tables, size_t s) {
  bool any = false;
  for (size_t c = 0; c < tables.controllers.size() && !any; ++c) {
    for (const JointMetrics& m : tables.Run(s, c).joints) any = any || !m.disturbances.empty();
  }
  if (!any) return;
  md << "Knocks (torque pulses): peak deviation from the reference after the pulse's start "
        "(deg) and recovery time after its end into 0.25 deg (s; never = not within the "
        "band before the next pulse or the run's end).\n\n"
     << "| controller | joint | pulse (s) | peak deviation | recovery |\n|---|---|---|---|---|\n";
  for (size_t c = 0; c < tables.controllers.size(); ++c) {
    const TableRun& run = tables.Run(s, c);
    for (const JointMetrics& m : run.joints) {
      for (const DisturbanceMetrics& d : m.disturbances) {
        md << "| " << Label(run.controller) << " | q" << d.joint << " | " << FormatFixed(d.start, 2)
           << "–" << FormatFixed(d.end, 2) << " | " << FormatFixed(d.peak_deviation, 3) << " | "
           << (d.recovery_time ? FormatFixed(*d.recovery_time, 3) : std::string("never")) << " |\n";
      }
    }
  }
  md << "\n";
}

void ClaimsTable(std::ostringstream& md, const SectionResult& section) {
  if (section.kind == SectionKind::kPaper) {
    md << "| claim | on the paper's numbers | in this simulation | evidence (ours) "
          "|\n|---|---|---|---|\n";
  } else {
    md << "| claim | in this simulation | evidence |\n|---|---|---|\n";
  }
  for (size_t k = 0; k < section.claims.size(); ++k) {
    const ClaimVerdict& ours = section.claims[k];
    md << "| " << ours.text << " | ";
    if (section.kind == SectionKind::kPaper)
      md << Verdict(section.claims_on_paper[k].holds) << " | ";
    md << "**" << Verdict(ours.holds) << "** | " << ours.evidence << " |\n";
  }
  md << "\n";
}

void FurtherMetrics(std::ostringstream& md, const Tables& tables, size_t s) {
  md << "\nOurs only, per joint q1 / q2 / q3. Over the whole run, per eq. (49): RMSE (deg) and "
        "IAE = ∫|e|dt (deg·s). After the transients: steady RMSE (deg) and limit cycle (peak to "
        "peak over each segment's last 2 s, deg). Control effort ∫u²dt (V²·s), share of samples "
        "saturated at ±12 V, chattering index (V/s), max |e| after first entering the band "
        "(deg).\n\n"
     << "| controller | RMSE (49) | IAE (49) | steady RMSE | limit cycle | effort | saturated | "
        "chattering | max e after band |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  // Each metric with its digits, in the heading's order.
  constexpr std::pair<Metric, int> kColumns[] = {
      {Metric::kRmse, 3},       {Metric::kIae, 3},
      {Metric::kSteadyRmse, 3}, {Metric::kLimitCycle, 3},
      {Metric::kEffort, 0},     {Metric::kSaturationFraction, 3},
      {Metric::kChattering, 2}, {Metric::kMaxErrorAfterSettling, 3},
  };
  for (size_t c = 0; c < tables.controllers.size(); ++c) {
    const TableRun& run = tables.Run(s, c);
    if (run.status != RunStatus::kOk) {
      md << "| " << run.controller << " | diverged at t = " << FormatFixed(run.failure_time, 3)
         << " s: " << run.failure_reason << " | | | | | | | |\n";
      continue;
    }
    md << "| " << run.controller;
    for (const auto& [metric, digits] : kColumns) md << " | " << PerJoint(run, metric, digits);
    md << " |\n";
  }
  md << "\n";
}

void PaperIaeNoteText(std::ostringstream& md, const Tables& tables) {
  const PaperIaeNote& note = tables.paper_iae_note;
  md << "### A note on the paper's IAE\n\n"
     << "In " << note.agreeing << " of the paper's " << note.pairs
     << " (RMSE, IAE) pairs, IAE = √10 × RMSE to four significant "
     << "digits (relative difference under 0.05 %)";
  for (const PaperIaeNote::Exception& e : note.exceptions) {
    md << "; the exception is " << e.experiment << " " << e.controller << " q" << e.joint
       << " (RMSE " << FormatFixed(e.rmse, 3) << ", IAE " << FormatFixed(e.iae, 3) << ")";
  }
  md << ". Eq. (49) does not imply that relation: ∫|e|dt = √10 × √((1/10)∫e²dt) would need a "
     << "constant |e| over a 10 s window. It is what √(∫e²dt) gives when RMSE is taken over "
     << "the same 10 s window, so we infer that the paper's tables are over the first 10 s "
     << "and that its IAE column is √(∫₀¹⁰ e² dt). That is an inference, not something the "
     << "paper states. Our RMSE agrees with the paper's far better over the first 10 s than "
     << "over the whole run: Σ log²(ours/paper) over the three joints";
  const PaperWindowNote& window = tables.paper_window_note;
  for (const PaperWindowNote::Row& r : window.rows) {
    if (r.experiment == "exp1" && r.controller == "abftsmc") {
      md << " is " << FormatFixed(r.first_10s, 2) << " for ABFTSMC on exp1 over the first 10 s "
         << "against " << FormatFixed(r.whole_run, 2) << " over the whole run";
    }
  }
  md << ", and summed over all " << window.rows.size() << " controller × experiment rows "
     << FormatFixed(window.first_10s, 1) << " against " << FormatFixed(window.whole_run, 1)
     << " (on the ideal plant). So the tables set RMSE₁₀ and IAE (paper) beside the paper's "
     << "columns, and the paper's claims are judged on them; the eq. (49) metrics over the "
     << "whole run are in the second table of each experiment.\n\n";
}

// Which build made these numbers, and from which inputs (their digests are in tables.json).
std::string BuildLine(const Tables& tables) {
  std::string plugins;
  for (const LoadedPlugin& p : LoadedPlugins()) {
    plugins += (plugins.empty() ? "" : ", ") + p.library.filename().string() + " (sha256 " +
               p.sha256.substr(0, 12) + ")";
  }
  return std::string("Made by eodbench ") + kVersion + " (git " + kGitDescribe + ") from " +
         std::to_string(tables.inputs.size()) +
         " input files, whose SHA-256 digests are in tables.json (`provenance`)" +
         (plugins.empty() ? "" : "; plugins: " + plugins) + ".";
}

}  // namespace

std::string TablesMarkdown(const Tables& tables) {
  std::ostringstream md;
  md << "# eodbench results beside the paper's Tables 4-9\n\n"
     << "Generated by `eodbench tables`; do not edit by hand. In the paper's sections each "
        "cell is **ours** (paper): our simulation of the EOD-3 arm (models/README.md), the "
        "paper's numbers measured on its real arm. Settling time in s (2.5 % band, mean over "
        "the reference's segments; — = a segment never settled). RMSE₁₀ and IAE (paper) are "
        "our errors computed the way the paper appears to have computed its columns, over the "
        "first 10 s: RMSE₁₀ = √((1/10) ∫₀¹⁰ e² dt) in deg and IAE (paper) = √(∫₀¹⁰ e² dt); see "
        "the note after the first section. The metrics are defined in bench/metrics/README.md "
        "and the scenarios in scenarios/README.md.\n\n"
     << BuildLine(tables) << "\n\n";
  bool noted = false;
  for (const SectionResult& section : tables.sections) {
    md << "## " << section.title << "\n\n";
    md << ParamsLineText(tables.controllers, section.params);
    for (size_t s : section.scenarios) {
      md << "### " << tables.scenarios[s] << "\n\n";
      if (!tables.descriptions[s].empty()) md << tables.descriptions[s] << "\n\n";
      if (section.kind == SectionKind::kPaper) {
        MainTable(md, tables, s);
      } else {
        PrecisionTable(md, tables, s);
      }
      FurtherMetrics(md, tables, s);
      if (section.kind == SectionKind::kPrecision) KnocksTable(md, tables, s);
    }
    if (section.kind == SectionKind::kPaper && !noted) {
      PaperIaeNoteText(md, tables);
      noted = true;
    }
    md << "### "
       << (section.kind == SectionKind::kPaper ? "The paper's claims (section VI)"
                                               : "Precision claims")
       << " in this section\n\n";
    ClaimsTable(md, section);
  }
  return md.str();
}

std::string ParamsLineText(std::span<const std::string> controllers,
                           std::span<const ParamsSource> sources) {
  // Sources made by hand may be left empty: the scenario's own gains.
  auto source = [&](size_t c) { return c < sources.size() ? sources[c] : ParamsSource{}; };
  bool all_scenario = true;
  for (size_t c = 0; c < controllers.size(); ++c) all_scenario &= !source(c).file;
  if (all_scenario) {
    return "Parameters: every controller's own (its defaults, then the scenario's `controllers` "
           "gains).\n\n";
  }
  std::string line = "Parameters: ";
  for (size_t c = 0; c < controllers.size(); ++c) {
    const ParamsSource p = source(c);
    line += (c ? "; " : "") + Label(controllers[c]) + " ";
    if (p.file) {
      line += "`" + p.set + "` (`" + p.file->generic_string() + "`)";
    } else {
      line += "the scenario's own";
    }
  }
  return line + ".\n\n";
}

}  // namespace eodbench
