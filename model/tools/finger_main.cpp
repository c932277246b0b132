// tweezers-finger: the fingertip design tool of Sec. II-B. For a skin (E or Shore A, radius
// a, thickness b), a grip force (or deformation) and a tool load, it prints what the grip
// does; --sweep varies E, a and b one at a time to show the paper's trends.
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/json.hpp"
#include "common/run_main.hpp"
#include "model/finger_skin.hpp"
#include "model/grip.hpp"
#include "model/kinematics.hpp"
#include "model/model_error.hpp"
#include "model/tool_params.hpp"

namespace {

using tweezers::common::Cli;
using tweezers::common::CliError;
using tweezers::common::JsonWriter;
namespace model = tweezers::model;

// The load of the tool's own weight with the hand still at home (q = 0, grip angle 0).
model::ToolLoad weight_at_home(const std::string& urdf) {
  const model::RobotModel robot = model::RobotModel::from_urdf_file(urdf);
  const model::ToolInertia tool = model::tool_inertia(robot);
  const model::LinkIndex tool_link = robot.link_index("tweezers");
  model::KinematicsWorkspace ws(robot);
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(robot.num_actuated());
  const Eigen::Isometry3d pose = model::link_pose(robot, ws, home, {}, tool_link);
  const Eigen::Vector3d axis = pose.linear() * robot.link(tool_link).axis;
  return model::passive_joint_load(tool, pose, axis, Eigen::Vector3d::Zero(), 0.0,
                                   Eigen::Vector3d(0.0, 0.0, -9.81), Eigen::Vector3d::Zero(),
                                   pose.translation());
}

struct Inputs {
  model::GripModel grip;
  double force = 0.0;
  model::ToolLoad load;
};

Inputs read_inputs(const Cli& cli) {
  model::GripModel base = model::grip_model_from_yaml_file(cli.get("config"));
  if (cli.has("youngs-modulus") && cli.has("shore-a")) {
    throw CliError("give --youngs-modulus or --shore-a, not both");
  }
  double e = base.skin.youngs_modulus();
  if (cli.has("youngs-modulus")) e = cli.get_double("youngs-modulus");
  if (cli.has("shore-a")) e = model::youngs_modulus_from_shore_a(cli.get_double("shore-a"));
  const double a = cli.has("radius") ? cli.get_double("radius") : base.skin.radius();
  const double b = cli.has("thickness") ? cli.get_double("thickness") : base.skin.thickness();
  model::TranslationalFriction friction = base.friction;
  if (cli.has("mu-ts")) friction.mu_ts = cli.get_double("mu-ts");
  if (cli.has("mu-td")) friction.mu_td = cli.get_double("mu-td");
  if (!(friction.mu_ts > 0.0) || !(friction.mu_td > 0.0) || friction.mu_td > friction.mu_ts) {
    throw CliError("friction needs 0 < mu_td <= mu_ts");
  }
  Inputs in{model::GripModel{model::FingerSkin(e, a, b), friction, base.spring}, 0.0, {}};
  if (cli.has("force") && cli.has("deformation")) {
    throw CliError("give --force or --deformation, not both");
  }
  if (cli.has("deformation")) {
    in.force = in.grip.skin.normal_force(cli.get_double("deformation"));
  } else {
    in.force = cli.get_double("force");
    in.grip.skin.deformation(in.force);  // refuses a force beyond Eq. 6 with the reason
  }
  if (cli.has("tangential-force") != cli.has("moment")) {
    throw CliError("give both --tangential-force and --moment, or neither (the tool's weight)");
  }
  if (cli.has("tangential-force")) {
    in.load.tangential_force = cli.get_double("tangential-force");
    in.load.normal_moment = cli.get_double("moment");
    if (in.load.tangential_force < 0.0 || in.load.normal_moment < 0.0) {
      throw CliError("--tangential-force and --moment are magnitudes (>= 0)");
    }
    in.load.signed_moment = in.load.normal_moment;
  } else {
    in.load = weight_at_home(cli.get("urdf"));
  }
  return in;
}

void window_json(JsonWriter& j, const char* key, const model::ForceWindow& w) {
  j.key(key).begin_object().key("exists").value(w.exists);
  j.key("lower").value(w.lower).key("upper").value(w.upper).end_object();
}

int report(const Inputs& in, bool json) {
  const model::GripAnalysis g = model::analyze_grip(in.grip, in.force, in.load);
  const model::ForceWindow point = model::point_contact_window(in.grip, in.load);
  const model::ForceWindow soft = model::soft_finger_window(in.grip, in.load);
  const auto& skin = in.grip.skin;
  if (json) {
    JsonWriter j;
    j.begin_object();
    j.key("youngs_modulus").value(skin.youngs_modulus()).key("radius").value(skin.radius());
    j.key("thickness").value(skin.thickness());
    j.key("mu_ts").value(in.grip.friction.mu_ts).key("mu_td").value(in.grip.friction.mu_td);
    j.key("grip_force").value(g.normal_force).key("deformation").value(g.deformation);
    j.key("contact_radius").value(g.contact_radius).key("mu_rs").value(g.mu_rs);
    j.key("mu_rd").value(g.mu_rd).key("max_moment").value(g.max_moment);
    j.key("max_moment_radial_springs")
        .value(skin.max_moment_radial_springs(in.force, in.grip.friction.mu_ts));
    j.key("max_tangential_force").value(g.max_tangential);
    j.key("skin_max_force").value(skin.max_force());
    j.key("tip_opening").value(g.tip_opening);
    j.key("load").begin_object().key("tangential_force").value(in.load.tangential_force);
    j.key("moment").value(in.load.normal_moment).end_object();
    j.key("contact_state").value(model::to_string(g.state));
    window_json(j, "point_contact_window", point);
    window_json(j, "soft_finger_window", soft);
    j.end_object();
    std::puts(j.str().c_str());
    return 0;
  }
  std::printf("skin: E %.4g MPa, radius a %.4g mm, thickness b %.4g mm; mu_ts %.3g, mu_td %.3g\n",
              skin.youngs_modulus() * 1e-6, skin.radius() * 1e3, skin.thickness() * 1e3,
              in.grip.friction.mu_ts, in.grip.friction.mu_td);
  std::printf("grip force         %10.4f N   (skin holds < %.4g N, Eq. 6)\n", g.normal_force,
              skin.max_force());
  std::printf("deformation d      %10.4f mm\n", g.deformation * 1e3);
  std::printf("contact radius c   %10.4f mm\n", g.contact_radius * 1e3);
  std::printf("mu_rs (3pi/16 mu c)%10.4f mm   mu_rd %.4f mm\n", g.mu_rs * 1e3, g.mu_rd * 1e3);
  std::printf("held moment        %10.4f N mm (mu_rs F_n: soft-finger up to this)\n",
              g.max_moment * 1e3);
  std::printf("  cross-check      %10.4f N mm (mu under the radial springs of Eq. 3)\n",
              skin.max_moment_radial_springs(in.force, in.grip.friction.mu_ts) * 1e3);
  std::printf("held tangential    %10.4f N    (mu_ts F_n)\n", g.max_tangential);
  std::printf("tip opening        %10.4f mm   (tweezers spring)\n", g.tip_opening * 1e3);
  std::printf("load F_t %.4g N, M_n %.4g N mm -> contact state: %s\n", in.load.tangential_force,
              in.load.normal_moment * 1e3, std::string(model::to_string(g.state)).c_str());
  const auto window = [](const char* name, const model::ForceWindow& w) {
    if (w.exists) {
      std::printf("%-13s for %.4g N < F_n < %.4g N\n", name, w.lower, w.upper);
    } else {
      std::printf("%-13s impossible under this load\n", name);
    }
  };
  window("point contact", point);
  window("soft-finger", soft);
  return 0;
}

struct SweepRow {
  std::string vary;
  double e, a, b;
  double d, c, mu_r, moment;
};

int sweep(const Inputs& in, bool json) {
  const double mu = in.grip.friction.mu_ts;
  const double e0 = in.grip.skin.youngs_modulus();
  const double a0 = in.grip.skin.radius();
  const double b0 = in.grip.skin.thickness();
  std::vector<SweepRow> rows;
  const auto add = [&](const std::string& vary, double e, double a, double b) {
    const model::FingerSkin skin(e, a, b);
    const double d = skin.deformation_or_nan(in.force);
    rows.push_back({vary, e, a, b, d, skin.contact_radius_or_nan(d),
                    skin.rotational_friction(in.force, mu), skin.max_moment(in.force, mu)});
  };
  for (double shore : {20.0, 30.0, 40.0, 50.0, 60.0, 70.0}) {
    add("E", model::youngs_modulus_from_shore_a(shore), a0, b0);
  }
  for (double k : {0.75, 1.0, 1.25, 1.5, 2.0}) add("a", e0, a0 * k, b0);
  for (double k : {0.5, 0.75, 1.0, 1.25}) {
    if (b0 * k < a0) add("b", e0, a0, b0 * k);
  }
  // A trend holds when mu_r moves the expected way between consecutive rows of a block:
  // down with E, up with a, up with b.
  const auto trend = [&](const std::string& vary, int sign) {
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i].vary != vary || rows[i - 1].vary != vary) continue;
      if (!(sign * (rows[i].mu_r - rows[i - 1].mu_r) > 0.0)) return false;
    }
    return true;
  };
  const bool softer = trend("E", -1), larger = trend("a", +1), thicker = trend("b", +1);
  if (json) {
    JsonWriter j;
    j.begin_object().key("grip_force").value(in.force).key("mu_ts").value(mu);
    j.key("rows").begin_array();
    for (const auto& r : rows) {
      j.begin_object().key("vary").value(r.vary).key("youngs_modulus").value(r.e);
      j.key("radius").value(r.a).key("thickness").value(r.b).key("deformation").value(r.d);
      j.key("contact_radius").value(r.c).key("mu_r").value(r.mu_r);
      j.key("max_moment").value(r.moment).end_object();
    }
    j.end_array().key("trends").begin_object();
    j.key("softer_more_rotational_friction").value(softer);
    j.key("larger_more_rotational_friction").value(larger);
    j.key("thicker_more_rotational_friction").value(thicker);
    j.end_object().end_object();
    std::puts(j.str().c_str());
  } else {
    std::printf("grip force %.4g N, mu_ts %.3g; one parameter varied per block\n", in.force, mu);
    std::printf("%-4s %9s %7s %7s %9s %9s %9s %11s\n", "vary", "E[MPa]", "a[mm]", "b[mm]", "d[mm]",
                "c[mm]", "mu_r[mm]", "Mmax[Nmm]");
    for (const auto& r : rows) {
      std::printf("%-4s %9.3f %7.2f %7.2f %9.4f %9.4f %9.4f %11.4f\n", r.vary.c_str(), r.e * 1e-6,
                  r.a * 1e3, r.b * 1e3, r.d * 1e3, r.c * 1e3, r.mu_r * 1e3, r.moment * 1e3);
    }
    std::printf("softer skin -> more rotational friction:  %s\n", softer ? "yes" : "NO");
    std::printf("larger finger -> more rotational friction: %s\n", larger ? "yes" : "NO");
    std::printf("thicker skin -> more rotational friction: %s\n", thicker ? "yes" : "NO");
  }
  return softer && larger && thicker ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("tweezers-finger",
          "Elastic fingertip analysis (Sec. II-B): deformation, contact radius, rotational "
          "friction and the contact state of the grip under a tool load.");
  cli.option("config", "FILE", "skin, friction and spring parameters", "config/robot/tweezers.yaml")
      .option("youngs-modulus", "PA", "skin Young's modulus (overrides the file)")
      .option("shore-a", "S", "skin hardness, Shore A 10..90 (Gent's relation)")
      .option("radius", "M", "fingertip radius a")
      .option("thickness", "M", "skin thickness b")
      .option("mu-ts", "MU", "static friction coefficient")
      .option("mu-td", "MU", "dynamic friction coefficient")
      .option("force", "N", "grip (normal) force", "3.0")
      .option("deformation", "M", "skin deformation d instead of --force")
      .option("urdf", "FILE", "robot description (for the default load)", "config/robot/hand.urdf")
      .option("tangential-force", "N", "tool load: tangential force at the grip (with --moment)")
      .option("moment", "NM", "tool load: moment about the grip normal (with --tangential-force)")
      .flag("sweep", "vary E (Shore A 20..70), a and b one at a time at --force")
      .flag("json", "print JSON")
      .epilog(
          "Default load: the tweezers' weight at the home pose, from the URDF's inertial.\n"
          "Examples:\n"
          "  tweezers-finger --shore-a 30 --radius 0.008 --thickness 0.003 --force 2\n"
          "  tweezers-finger --sweep --force 1 --json\n"
          "Exit status: 0 ok (with --sweep: the paper's trends hold), 1 bad input or a trend\n"
          "broken, 2 usage error.\n");
  if (auto code = cli.parse(argc, argv)) return *code;
  return tweezers::common::run_main("tweezers-finger", [&]() -> int {
    if (!cli.positionals().empty()) throw CliError("unexpected argument " + cli.positionals()[0]);
    const Inputs in = read_inputs(cli);
    return cli.has("sweep") ? sweep(in, cli.has("json")) : report(in, cli.has("json"));
  });
}
