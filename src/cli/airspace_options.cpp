// The airspace flags of `optiline xc`, `optiline report` and `optiline batch xc` (design note
// src/xc/AIRSPACE.md).
#include "cli/airspace_options.hpp"

#include "batch/content_hash.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"

namespace optiline::cli {

void add_airspace_options(CLI::App& app, AirspaceArgs& args) {
  app.add_option("--airspace", args.files,
                 "check the flight against the airspaces of an OpenAir file (original or "
                 "extended format); repeatable: --airspace A.txt --airspace B.txt");
  app.add_option("--airspace-classes", args.classes,
                 "check only these AC classes or AY types, comma-separated (e.g. "
                 "\"C,D,CTR,R,P\"; case-insensitive)");
}

std::shared_ptr<const LoadedAirspace> load_airspace(const AirspaceArgs& args) {
  if (args.files.empty()) {
    if (!args.classes.empty()) throw core::InputError("--airspace-classes", "needs --airspace");
    return nullptr;
  }
  auto out = std::make_shared<LoadedAirspace>();
  out->set = xc::read_airspace_files(args.files);
  out->options.classes = xc::split_class_list(args.classes);
  if (!args.classes.empty() && out->options.classes.empty()) {
    throw core::InputError("--airspace-classes", "no class or type named");
  }
  std::string all;
  for (const std::string& f : args.files) {
    all += batch::sha256_hex(core::read_file(f, xc::kMaxOpenAirBytes)) + "|";
  }
  out->key = batch::sha256_hex(all + args.classes);
  return out;
}

std::string airspace_summary_text(const model::XcScore& score) {
  if (!score.airspace) return "";
  const model::XcAirspaceCheck& a = *score.airspace;
  std::string t = "airspace " + std::to_string(a.airspaces_read) + " read, " +
                  std::to_string(a.violations.size()) + " violated, " +
                  std::to_string(a.skipped.size()) + " skipped\n";
  for (const auto& v : a.violations) {
    t += "         VIOLATION " + v.name + " [" + v.cls + ", " + v.floor + " - " + v.ceiling +
         "]: " + v.enter_utc + " to " + v.exit_utc + ", " + std::to_string(v.entries) + " entr" +
         (v.entries == 1 ? "y" : "ies") + ", " + std::to_string(v.fixes_inside) +
         " fixes, deepest " +
         (v.max_vertical_inside_m ? core::format_fixed(*v.max_vertical_inside_m, 0) + " m"
                                  : std::string("n/a (GND-UNL)")) +
         "\n";
  }
  for (const auto& s : a.skipped) t += "         skipped   " + s.name + ": " + s.reason + "\n";
  return t;
}

}  // namespace optiline::cli
