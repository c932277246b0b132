#include "common/component_argv.hpp"

#include <stdexcept>

#include "common/cli.hpp"

namespace tweezers::common {

namespace {

constexpr const char* kComponent = "--component";

std::string join_cpus(const std::vector<int>& cpus) {
  std::string out;
  for (const int c : cpus) {
    if (!out.empty()) out += ',';
    out += std::to_string(c);
  }
  return out;
}

int parse_number(const std::string& what, const std::string& text, int min, int max) {
  long long n = 0;
  try {
    n = parse_int(text, what);
  } catch (const CliError&) {
    throw std::invalid_argument(what + " '" + text + "' is not a whole number");
  }
  if (n < min || n > max) {
    throw std::invalid_argument(what + " " + text + " is not in [" + std::to_string(min) + ", " +
                                std::to_string(max) + "]");
  }
  return static_cast<int>(n);
}

std::vector<int> parse_cpus(const std::string& component, const std::string& text) {
  std::vector<int> cpus;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    cpus.push_back(parse_number(component + ": --cpus item", item, 0, 1023));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cpus;
}

}  // namespace

std::vector<std::string> component_argv(const std::vector<ComponentRun>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) {
    if (r.component.empty() || r.component[0] == '-') {
      throw std::invalid_argument("component name '" + r.component + "' is empty or an option");
    }
    out.insert(out.end(), {kComponent, r.component});
    if (r.rt_priority > 0) out.insert(out.end(), {"--rt-priority", std::to_string(r.rt_priority)});
    if (!r.cpus.empty()) out.insert(out.end(), {"--cpus", join_cpus(r.cpus)});
    out.emplace_back("--");
    for (const auto& a : r.args) {
      if (a == kComponent) {
        throw std::invalid_argument(r.component + ": an argument '--component' would end its " +
                                    "arguments in a composed process");
      }
      out.push_back(a);
    }
  }
  return out;
}

std::vector<ComponentRun> parse_component_argv(const std::vector<std::string>& argv) {
  std::vector<ComponentRun> runs;
  std::size_t i = 0;
  const auto next = [&](const std::string& what) -> const std::string& {
    if (i + 1 >= argv.size()) throw std::invalid_argument(what + " needs a value");
    return argv[++i];
  };
  while (i < argv.size()) {
    if (argv[i] != kComponent) {
      throw std::invalid_argument("expected --component NAME, got '" + argv[i] + "'");
    }
    ComponentRun r;
    r.component = next("--component");
    if (r.component.empty() || r.component[0] == '-') {
      throw std::invalid_argument("--component needs a name, got '" + r.component + "'");
    }
    for (++i; i < argv.size() && argv[i] != "--"; ++i) {
      if (argv[i] == "--rt-priority") {
        r.rt_priority = parse_number(r.component + ": --rt-priority", next("--rt-priority"), 0, 99);
      } else if (argv[i] == "--cpus") {
        r.cpus = parse_cpus(r.component, next("--cpus"));
      } else {
        throw std::invalid_argument(r.component + ": '" + argv[i] +
                                    "' is not --rt-priority, --cpus or -- (before its arguments)");
      }
    }
    if (i >= argv.size())
      throw std::invalid_argument(r.component + ": no '--' before its arguments");
    for (++i; i < argv.size() && argv[i] != kComponent; ++i) r.args.push_back(argv[i]);
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace tweezers::common
