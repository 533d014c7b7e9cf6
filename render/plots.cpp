#include "render/plots.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gs::render {

namespace {

struct Curve {
  const char* expr;   // gnuplot y expression; col(x) is column("x")
  const char* title;
  const char* style;  // extra plot style (axis, dash)
};

struct Panel {
  const char* ylabel;
  std::vector<Curve> curves;
  const char* y2label = nullptr;  // set when some curve uses axes x1y2
};

struct Figure {
  const char* file;
  const char* heading;
  std::vector<Panel> panels;  // stacked, sharing the time axis
};

// The rear torque is the sum of the two tandem drive torques (at the wheels); ratios are left
// out where the rear torque is too small for the ratio to mean anything.
const char* kRearTorque = "(col(\"sprocket_torque_left_Nm\")+col(\"sprocket_torque_right_Nm\"))";

std::vector<Figure> figures() {
  const std::string rear = kRearTorque;
  static const std::string ratioActual =
      "(abs(" + rear + ")>200 ? col(\"front_torque_actual_Nm\")/" + rear + " : NaN)";
  static const std::string ratioDesired =
      "(abs(" + rear + ")>200 ? col(\"front_torque_desired_Nm\")/" + rear + " : NaN)";
  static const std::string rearSum = rear;
  return {
      {"front_torque", "Front wheel torque: desired and actual (cf. thesis Fig. 4.10)",
       {{"torque [N m]",
         {{"col(\"front_torque_desired_Nm\")", "desired", "dt 2 lw 2"},
          {"col(\"front_torque_actual_Nm\")", "actual", "lw 1.5"}}}}},
      {"pressures", "Hydrostatic circuit pressures (cf. thesis Fig. 4.11)",
       {{"pressure [bar]",
         {{"col(\"pressure_high_bar\")", "high side", "lw 1.5"},
          {"col(\"pressure_low_bar\")", "low side", "lw 1.5"}}}}},
      {"speeds", "Engine and wheel speeds (cf. thesis Fig. 4.12)",
       {{"engine speed [rpm]",
         {{"col(\"engine_speed_rpm\")", "engine", "lw 1.5"},
          {"col(\"engine_desired_rpm\")", "engine desired (governor set point)", "dt 2"}}},
        {"wheel speed [rpm]",
         {{"col(\"wheel_speed_fl_rpm\")", "front left", "lw 1.5"},
          {"col(\"wheel_speed_fr_rpm\")", "front right", "lw 1.5 dt 3"},
          {"col(\"wheel_speed_rear_rpm\")", "rear (mean of 4)", "lw 1.5"}}}}},
      {"displacements", "Pump and wheel-motor displacements (cf. thesis Fig. 4.13)",
       {{"displacement [cm^3/rev]",
         {{"col(\"pump_displacement_cc\")", "pump", "lw 1.5"},
          {"col(\"motor_displacement_left_cc\")", "motor left", "lw 1.5"},
          {"col(\"motor_displacement_right_cc\")", "motor right", "lw 1.5 dt 2"}}}}},
      {"vehicle_speed", "Vehicle speed and gear (cf. thesis Fig. 4.14)",
       {{"vehicle speed [km/h]",
         {{"col(\"vehicle_speed_kmh\")", "vehicle speed", "lw 2"},
          {"col(\"gear_engaged\")", "gear engaged (right axis)", "axes x1y2 lw 1 dt 2"}},
         "gear [-] (F+, R-, 0 = N)"}}},
      {"torque_ratio", "Front/rear torque split (cf. thesis Fig. 4.15)",
       {{"torque ratio front/rear [-]",
         {{ratioDesired.c_str(), "desired front / rear", "dt 2 lw 2"},
          {ratioActual.c_str(), "actual front / rear", "lw 1.5"}}},
        {"torque [N m]",
         {{"col(\"front_torque_actual_Nm\")", "front (hydrostatic)", "lw 1.5"},
          {rearSum.c_str(), "rear (tandems)", "lw 1.5"}}}}},
      {"operator", "Operator inputs, gear and AWD state",
       {{"throttle, brake, inching [%]",
         {{"col(\"throttle_pct\")", "throttle", "lw 1.5"},
          {"col(\"brake_pct\")", "brake", "lw 1.5"},
          {"col(\"inching_pct\")", "inching", "lw 1.5 dt 2"}}},
        {"gear [-]",
         {{"col(\"gear\")", "gear selected", "lw 2"},
          {"col(\"gear_engaged\")", "gear engaged", "lw 1.5 dt 2"},
          {"col(\"awd_button\")", "AWD button (right axis)", "axes x1y2 lw 1.5"},
          {"col(\"awd_active\")", "AWD active (right axis)", "axes x1y2 lw 1.5 dt 3"}},
         "AWD [0/1]"}}},
  };
}

std::set<std::string> csvHeader(const std::string& csvPath) {
  std::ifstream f(csvPath);
  std::string line;
  if (!f || !std::getline(f, line)) throw std::runtime_error("plots: cannot read " + csvPath);
  std::set<std::string> cols;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cols.insert(c);
  return cols;
}

void requireColumns(const std::string& expr, const std::set<std::string>& cols, const std::string& csv) {
  for (size_t p = expr.find("col(\""); p != std::string::npos; p = expr.find("col(\"", p + 1)) {
    const size_t a = p + 5, b = expr.find('"', a);
    const std::string name = expr.substr(a, b - a);
    if (!cols.count(name)) throw std::runtime_error("plots: " + csv + " has no column " + name);
  }
}

std::string quoted(const std::string& t);

std::string gnuplotScript(const std::vector<Figure>& figs, const std::string& csvPath, const std::string& dir,
                          const std::string& titleText, std::vector<std::string>& tmpFiles) {
  const std::string csv = quoted(csvPath), title = quoted(titleText);
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\n"
    << "col(n) = column(n)\n"
    << "set termoption noenhanced\nset grid\nset key top left opaque box\nset xlabel 'time [s]'\n";
  for (const Figure& f : figs) {
    const int n = int(f.panels.size());
    const std::string tmp = dir + "/." + f.file + ".tmp.png";
    tmpFiles.push_back(tmp);
    s << "set terminal pngcairo size 1200," << (n == 1 ? 600 : 380 * n) << " font 'sans,11'\n"
      << "set output '" << quoted(tmp) << "'\n"
      << "set multiplot layout " << n << ",1 title '" << f.heading << "  -  " << title << "'\n";
    for (const Panel& p : f.panels) {
      s << "set ylabel '" << p.ylabel << "'\n";
      if (p.y2label) s << "set y2label '" << p.y2label << "'\nset y2tics\nset ytics nomirror\n";
      else s << "unset y2label\nunset y2tics\nset ytics mirror\n";
      s << "plot ";
      for (size_t i = 0; i < p.curves.size(); ++i) {
        const Curve& c = p.curves[i];
        s << (i ? ", " : "") << "'" << csv << "' using (col(\"t_s\")):(" << c.expr << ") with lines "
          << c.style << " title '" << c.title << "'";
      }
      s << "\n";
    }
    s << "unset multiplot\nset output\n";
  }
  return s.str();
}

// gnuplot single-quoted strings: a quote is written twice.
std::string quoted(const std::string& t) {
  std::string q;
  for (char c : t) q += (c == '\'' ? std::string("''") : std::string(1, c));
  return q;
}

std::string lastLine(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs gnuplot on a script file; returns "" or what went wrong.
std::string runGnuplot(const std::string& script, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int lf = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (lf >= 0) dup2(lf, STDERR_FILENO);
    const int nul = ::open("/dev/null", O_RDWR);
    if (nul >= 0) {
      dup2(nul, STDIN_FILENO);
      dup2(nul, STDOUT_FILENO);
    }
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    std::fprintf(stderr, "cannot run gnuplot (%s); install it with scripts/setup.sh\n", std::strerror(errno));
    _exit(127);
  }
  if (pid < 0) return std::string("cannot start gnuplot (") + std::strerror(errno) + ")";
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0) return "";
  const std::string why = lastLine(log);
  return why.empty() ? "gnuplot failed" : why;
}

}  // namespace

std::vector<std::string> writePlots(const std::string& csvPath, const std::string& outDir,
                                    const std::string& title) {
  const std::vector<Figure> figs = figures();
  const std::set<std::string> cols = csvHeader(csvPath);
  for (const Figure& f : figs)
    for (const Panel& p : f.panels)
      for (const Curve& c : p.curves) requireColumns(std::string(c.expr) + " col(\"t_s\")", cols, csvPath);
  const std::string dir = outDir + "/plots";
  if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw std::runtime_error("plots: cannot create " + dir + " (" + std::strerror(errno) + ")");
  std::vector<std::string> tmps;
  const std::string script = dir + "/.plots.gp", log = dir + "/.plots.log";
  {
    std::ofstream f(script);
    f << gnuplotScript(figs, csvPath, dir, title, tmps);
    if (!f) throw std::runtime_error("plots: cannot write " + script);
  }
  const std::string err = runGnuplot(script, log);
  std::remove(script.c_str());
  std::remove(log.c_str());
  std::vector<std::string> out;
  for (size_t i = 0; i < figs.size(); ++i) {
    const std::string final = dir + "/" + figs[i].file + ".png";
    if (err.empty() && std::rename(tmps[i].c_str(), final.c_str()) == 0) out.push_back(final);
  }
  if (!err.empty() || out.size() != figs.size()) {
    for (const std::string& t : tmps) std::remove(t.c_str());
    for (const std::string& o : out) std::remove(o.c_str());
    rmdir(dir.c_str());  // only if empty: never removes someone's files
    throw std::runtime_error("plots: " + (err.empty() ? std::string("cannot move the figures into place") : err));
  }
  return out;
}

}  // namespace gs::render
