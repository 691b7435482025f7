// One way of reading a tool's command line (boost::program_options): options spelt out in full (no
// abbreviations, so a typo is never taken for another option), a value that does not parse is
// refused naming its option (never turned into 0), and a word that is no option is an error.
// Header-only; link Boost.ProgramOptions.
#pragma once

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace endurance_common {

/// Fills `vm` from argv; returns "" or the error, naming the option.
inline std::string parseCommandLine(int argc, char** argv,
                                    const boost::program_options::options_description& options,
                                    boost::program_options::variables_map* vm) {
  namespace po = boost::program_options;
  try {
    const int style =
        po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    const po::parsed_options parsed =
        po::command_line_parser(argc, argv).options(options).style(style).run();
    // boost keeps a word that is no option aside instead of refusing it: refuse it here.
    const std::vector<std::string> stray =
        po::collect_unrecognized(parsed.options, po::include_positional);
    if (!stray.empty()) return "unknown argument '" + stray.front() + "'";
    po::store(parsed, *vm);
    po::notify(*vm);
  } catch (const po::error& e) {
    return e.what();
  }
  return "";
}

}  // namespace endurance_common
