#include "common/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>

#include "common/build_info.hpp"
#include "common/clock.hpp"

namespace tweezers::common {

double parse_double(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    throw CliError(what + ": '" + text + "' is not a finite number");
  }
  return value;
}

long long parse_int(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw CliError(what + ": '" + text + "' is not an integer");
  }
  return value;
}

std::vector<double> parse_double_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  std::size_t index = 0;
  while (std::getline(ss, item, ',')) {
    out.push_back(parse_double(item, what + "[" + std::to_string(index++) + "]"));
  }
  if (out.empty()) throw CliError(what + ": expected a comma-separated list of numbers");
  return out;
}

Cli::Cli(std::string program, std::string summary)
    : program_(std::move(program)), name_(program_), summary_(std::move(summary)) {
  flag("help", "show this help and exit");
}

void Cli::declare(const std::string& name, Spec s) {
  if (specs_.count(name) != 0) throw CliError("internal: option --" + name + " declared twice");
  order_.push_back(name);
  specs_[name] = std::move(s);
}

Cli& Cli::flag(const std::string& name, const std::string& help) {
  declare(name, Spec{"", help, std::nullopt, true, false});
  return *this;
}

Cli& Cli::option(const std::string& name, const std::string& metavar, const std::string& help,
                 std::optional<std::string> default_value) {
  declare(name, Spec{metavar, help, std::move(default_value), false, false});
  return *this;
}

Cli& Cli::multi(const std::string& name, const std::string& metavar, const std::string& help) {
  declare(name, Spec{metavar, help, std::nullopt, false, true});
  return *this;
}

Cli& Cli::positional(const std::string& name, const std::string& help) {
  positional_specs_.emplace_back(name, help);
  return *this;
}

Cli& Cli::epilog(const std::string& text) {
  epilog_ = text;
  return *this;
}

Cli& Cli::environment(const std::string& variable, const std::string& help) {
  for (auto& [var, text] : environment_) {
    if (var == variable) {
      text = help;
      return *this;
    }
  }
  environment_.emplace_back(variable, help);
  return *this;
}

Cli& Cli::command(const std::string& name, const std::string& summary) {
  for (const Cli& c : commands_) {
    if (c.name_ == name) throw CliError("internal: subcommand " + name + " declared twice");
  }
  Cli& c = commands_.emplace_back(program_ + " " + name, summary);
  c.name_ = name;
  return c;
}

const Cli& Cli::subcommand(const std::string& name) const {
  for (const Cli& c : commands_) {
    if (c.name_ == name) return c;
  }
  throw CliError("internal: subcommand " + name + " was never declared");
}

const Cli::Spec& Cli::spec(const std::string& name) const {
  auto it = specs_.find(name);
  if (it == specs_.end()) throw CliError("internal: option --" + name + " was never declared");
  return it->second;
}

std::string Cli::footer(bool root) const {
  std::string out;
  if (!commands_.empty()) {
    out += "Run '" + program_ + " COMMAND --help' for a command's own options.\n";
  }
  std::vector<std::pair<std::string, std::string>> env = environment_;
  if (root) {
    env.emplace_back("TWEEZERS_CLOCK",
                     "the time base of every stamp: monotonic (default) or tai (hosts under PTP)");
  }
  if (!env.empty()) {
    out += std::string(out.empty() ? "" : "\n") + "Environment:\n";
    for (const auto& [var, help] : env) out += "  " + var + "\n      " + help + "\n";
  }
  if (!epilog_.empty()) out += std::string(out.empty() ? "" : "\n") + epilog_;
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

void Cli::build(CLI::App& app, std::map<const Cli*, std::map<std::string, CLI::Option*>>& handles,
                bool root) const {
  // Our own -h/--help and --version flags, so that parse_or_throw() reports them as flags
  // instead of CLI11's exceptions.
  app.set_help_flag();
  app.footer(footer(root));
  auto& mine = handles[this];
  for (const auto& name : order_) {
    const Spec& s = specs_.at(name);
    const std::string names = name == "help" ? "-h,--help" : "--" + name;
    CLI::Option* opt = nullptr;
    if (s.is_flag) {
      opt = app.add_flag(names, s.help);
    } else {
      opt = app.add_option(names, s.help);
      opt->type_name(s.metavar);
      if (s.is_multi) {
        opt->expected(1, CLI::detail::expected_max_vector_size)->allow_extra_args();
        opt->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      } else {
        opt->expected(1);
        opt->multi_option_policy(CLI::MultiOptionPolicy::Throw);
      }
      if (s.default_value) opt->default_str(*s.default_value);
    }
    mine[name] = opt;
  }
  if (root) {
    const std::string help = "show the version, the commit and Fast DDS's version, and exit";
    mine["version"] = app.add_flag("--version", help);
  }
  if (!positional_specs_.empty()) {
    std::string metavar;
    std::string help;
    for (const auto& [name, text] : positional_specs_) {
      metavar += (metavar.empty() ? "" : " ") + name;
      help += (help.empty() ? "" : "; ") + name + ": " + text;
    }
    CLI::Option* opt = app.add_option("arguments", std::as_const(help));
    opt->type_name(metavar);
    opt->expected(1, CLI::detail::expected_max_vector_size);
    opt->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    // CLI11 gives a positional a second value only when it allows extra arguments (a
    // vector-bound one does so by itself; this one is bound to nothing).
    opt->allow_extra_args(true);
    mine[" positional"] = opt;
  }
  for (const Cli& c : commands_) {
    CLI::App* sub = app.add_subcommand(c.name_, c.summary_);
    c.build(*sub, handles, false);
  }
  if (!commands_.empty()) app.require_subcommand(0, 1);
}

void Cli::collect(const CLI::App& app,
                  const std::map<const Cli*, std::map<std::string, CLI::Option*>>& handles) {
  values_.clear();
  positionals_.clear();
  chosen_.clear();
  for (const auto& [name, opt] : handles.at(this)) {
    if (opt->count() == 0) continue;
    if (name == " positional") {
      positionals_ = opt->results();
    } else if (specs_.count(name) != 0 && specs_.at(name).is_flag) {
      values_[name].push_back("1");
    } else if (name == "version") {
      values_[name].push_back("1");
    } else {
      values_[name] = opt->results();
    }
  }
  for (Cli& c : commands_) {
    const CLI::App* sub = app.get_subcommand(c.name_);
    if (sub->parsed()) {
      chosen_ = c.name_;
      c.collect(*sub, handles);
    } else {
      c.values_.clear();
      c.positionals_.clear();
    }
  }
}

void Cli::parse_or_throw(int argc, const char* const* argv) {
  CLI::App app(summary_, program_);
  std::map<const Cli*, std::map<std::string, CLI::Option*>> handles;
  build(app, handles, true);
  // CLI11 reads the arguments back to front from a vector (argv[0] is the program).
  std::vector<std::string> args;
  for (int i = argc - 1; i > 0; --i) args.emplace_back(argv[i]);
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw CliError(std::string(e.what()) + " (see --help)");
  }
  collect(app, handles);
}

std::optional<int> Cli::parse(int argc, const char* const* argv) {
  try {
    parse_or_throw(argc, argv);
  } catch (const CliError& e) {
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), e.what());
    return 2;
  }
  if (values_.count("version") != 0) {
    std::printf("%s\n", version_text(program_).c_str());
    return 0;
  }
  // The deepest command asked for help shows its own page.
  const Cli* shown = has("help") ? this : nullptr;
  for (const Cli* c = this; !c->chosen_.empty();) {
    c = &c->subcommand(c->chosen_);
    if (c->has("help")) shown = c;
  }
  if (shown != nullptr) {
    std::fputs(shown->usage().c_str(), stdout);
    return 0;
  }
  // Every executable parses its command line first: the time base is fixed here, and a
  // bad $TWEEZERS_CLOCK stops it at start-up, before any stamp is taken.
  try {
    (void)time_base_from_env();
  } catch (const ClockError& e) {
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), e.what());
    return 2;
  }
  (void)process_time_base();
  return std::nullopt;
}

bool Cli::has(const std::string& name) const {
  const Spec& s = spec(name);
  return values_.count(name) > 0 || s.default_value.has_value();
}

std::string Cli::get(const std::string& name) const {
  const Spec& s = spec(name);
  auto it = values_.find(name);
  if (it != values_.end() && !it->second.empty()) return it->second.back();
  if (s.default_value) return *s.default_value;
  throw CliError("option --" + name + " is required");
}

std::string Cli::get_or(const std::string& name, const std::string& fallback) const {
  return has(name) ? get(name) : fallback;
}

double Cli::get_double(const std::string& name) const {
  return parse_double(get(name), "--" + name);
}

long long Cli::get_int(const std::string& name) const {
  return parse_int(get(name), "--" + name);
}

std::vector<double> Cli::get_doubles(const std::string& name) const {
  return parse_double_list(get(name), "--" + name);
}

const std::vector<std::string>& Cli::get_all(const std::string& name) const {
  static const std::vector<std::string> kEmpty;
  spec(name);
  auto it = values_.find(name);
  return it == values_.end() ? kEmpty : it->second;
}

std::string Cli::usage() const {
  CLI::App app(summary_, program_);
  std::map<const Cli*, std::map<std::string, CLI::Option*>> handles;
  build(app, handles, program_ == name_);
  return app.help();
}

}  // namespace tweezers::common
