#include "common/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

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
    : program_(std::move(program)), summary_(std::move(summary)) {
  flag("help", "show this help and exit");
}

Cli& Cli::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, std::nullopt, true, false};
  return *this;
}

Cli& Cli::option(const std::string& name, const std::string& metavar, const std::string& help,
                 std::optional<std::string> default_value) {
  order_.push_back(name);
  specs_[name] = Spec{metavar, help, std::move(default_value), false, false};
  return *this;
}

Cli& Cli::multi(const std::string& name, const std::string& metavar, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{metavar, help, std::nullopt, false, true};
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

const Cli::Spec& Cli::spec(const std::string& name) const {
  auto it = specs_.find(name);
  if (it == specs_.end()) throw CliError("internal: option --" + name + " was never declared");
  return it->second;
}

void Cli::parse_or_throw(int argc, const char* const* argv) {
  values_.clear();
  positionals_.clear();
  std::string current_multi;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
      current_multi.clear();
      std::string name = arg.substr(2);
      std::optional<std::string> inline_value;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      auto it = specs_.find(name);
      if (it == specs_.end()) throw CliError("unknown option --" + name + " (see --help)");
      const Spec& s = it->second;
      if (s.is_flag) {
        if (inline_value) throw CliError("option --" + name + " takes no value");
        values_[name].push_back("1");
        continue;
      }
      if (inline_value) {
        values_[name].push_back(*inline_value);
      } else {
        if (i + 1 >= argc) throw CliError("option --" + name + " needs a value " + s.metavar);
        values_[name].push_back(argv[++i]);
      }
      if (!s.is_multi && values_[name].size() > 1) {
        throw CliError("option --" + name + " given more than once");
      }
      if (s.is_multi) current_multi = name;
    } else if (!current_multi.empty() && arg.rfind("-", 0) != 0) {
      values_[current_multi].push_back(arg);
    } else {
      positionals_.push_back(arg);
    }
  }
}

std::optional<int> Cli::parse(int argc, const char* const* argv) {
  try {
    parse_or_throw(argc, argv);
  } catch (const CliError& e) {
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), e.what());
    return 2;
  }
  if (has("help")) {
    std::fputs(usage().c_str(), stdout);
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
  std::ostringstream out;
  out << "usage: " << program_ << " [options]";
  for (const auto& [name, help] : positional_specs_) out << " " << name;
  out << "\n\n" << summary_ << "\n";
  if (!positional_specs_.empty()) {
    out << "\narguments:\n";
    for (const auto& [name, help] : positional_specs_)
      out << "  " << name << "\n      " << help << "\n";
  }
  out << "\noptions:\n";
  for (const auto& name : order_) {
    const Spec& s = specs_.at(name);
    out << "  --" << name;
    if (!s.is_flag) out << " " << s.metavar << (s.is_multi ? "..." : "");
    out << "\n      " << s.help;
    if (s.default_value) out << " (default: " << *s.default_value << ")";
    out << "\n";
  }
  if (!epilog_.empty()) out << "\n" << epilog_ << "\n";
  return out.str();
}

}  // namespace tweezers::common
