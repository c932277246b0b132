#pragma once
// The one command-line parser of every tweezers executable, on CLI11. It knows -h/--help
// (a usage page, exit 0) and --version (version, commit, Fast DDS version, exit 0), and
// refuses unknown options, stray arguments (a program that declares no positional takes
// none), missing values, repeated single options and bad numbers with a message naming
// them (exit 2), so no tool silently ignores what it was told. Subcommands
// (`tweezers-sim render`) have options of their own; a parent's options are not taken
// after a subcommand's name, nor a subcommand's before it.
#include <list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace tweezers::common {

class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Cli {
 public:
  Cli(std::string program, std::string summary);

  // A boolean switch: --name.
  Cli& flag(const std::string& name, const std::string& help);
  // An option with a value: --name VALUE or --name=VALUE. With a default it is always set.
  Cli& option(const std::string& name, const std::string& metavar, const std::string& help,
              std::optional<std::string> default_value = std::nullopt);
  // An option that may repeat (--image a.png --image b.png) or take several values
  // (--image a.png b.png): all values are kept in order.
  Cli& multi(const std::string& name, const std::string& metavar, const std::string& help);
  // Positional arguments ("files..."), shown in the usage line. Without one, any
  // positional argument is refused.
  Cli& positional(const std::string& name, const std::string& help);
  // Extra text shown after the options (examples, exit codes).
  Cli& epilog(const std::string& text);
  // An environment variable the program reads (a fallback of an option, a switch): listed
  // in --help. $TWEEZERS_CLOCK is listed for every program.
  Cli& environment(const std::string& variable, const std::string& help);
  // A subcommand with options of its own (declare them on the returned Cli, which lives
  // as long as this one). At most one is given; which one, chosen_command() says.
  Cli& command(const std::string& name, const std::string& summary);

  // Parses argv and fixes the time base (clock.hpp). Returns an exit code when the
  // program should stop now (0 after --help or --version, 2 after a usage error or a bad
  // $TWEEZERS_CLOCK, already printed), nullopt to carry on.
  std::optional<int> parse(int argc, const char* const* argv);
  // As parse(), but throws CliError instead of printing (for tests); --help and
  // --version are then plain flags (has("help")).
  void parse_or_throw(int argc, const char* const* argv);

  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;  // throws CliError if not given
  std::string get_or(const std::string& name, const std::string& fallback) const;
  double get_double(const std::string& name) const;
  long long get_int(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name) const;  // "1,2,3"
  const std::vector<std::string>& get_all(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  // The subcommand given ("" for none) and its parsed options.
  const std::string& chosen_command() const { return chosen_; }
  const Cli& subcommand(const std::string& name) const;

  std::string usage() const;
  const std::string& program() const { return program_; }

 private:
  struct Spec {
    std::string metavar;
    std::string help;
    std::optional<std::string> default_value;
    bool is_flag = false;
    bool is_multi = false;
  };
  const Spec& spec(const std::string& name) const;
  void declare(const std::string& name, Spec s);
  // Declares this Cli's options on app; the options' handles go into handles.
  void build(CLI::App& app, std::map<const Cli*, std::map<std::string, CLI::Option*>>& handles,
             bool root) const;
  void collect(const CLI::App& app,
               const std::map<const Cli*, std::map<std::string, CLI::Option*>>& handles);
  std::string footer(bool root) const;

  std::string program_;
  std::string name_;  // as a subcommand; the program's name at the root
  std::string summary_;
  std::string epilog_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::vector<std::pair<std::string, std::string>> positional_specs_;
  std::vector<std::pair<std::string, std::string>> environment_;
  std::list<Cli> commands_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positionals_;
  std::string chosen_;
};

// Parses "1.5" strictly (the whole text must be a finite number); what names the value
// in the error.
double parse_double(const std::string& text, const std::string& what);
long long parse_int(const std::string& text, const std::string& what);
std::vector<double> parse_double_list(const std::string& text, const std::string& what);

}  // namespace tweezers::common
