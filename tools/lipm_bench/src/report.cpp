#include "stride/lipm_bench/report.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace stride::lipm_bench {

namespace {

bool writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path);
    if (!f) {
        std::fprintf(stderr, "lipm_bench: cannot write %s (does the --out folder exist?)\n",
                     path.c_str());
        return false;
    }
    f << text;
    return static_cast<bool>(f);
}

bool runGnuplot(const std::string& dir, const std::string& name, const std::string& script) {
    const std::string path = dir + "/" + name + ".gp";
    if (!writeText(path, script)) return false;
    const std::string cmd = "cd '" + dir + "' && gnuplot '" + name + ".gp'";
    if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "lipm_bench: gnuplot failed on %s\n", path.c_str());
        return false;
    }
    return true;
}

}  // namespace

bool writeSamplesCsv(const SimResult& r, const std::string& path) {
    std::string s =
        "t_s,com_x_m,com_y_m,com_vx_m_s,com_vy_m_s,dcm_x_m,dcm_y_m,stance_x_m,stance_y_m,"
        "stance_left,swing_x_m,swing_y_m,swing_z_m,target_x_m,target_y_m,planned_T_s,push_x_n,"
        "push_y_n\n";
    char buf[512];
    for (const SimSample& x : r.samples) {
        std::snprintf(
            buf, sizeof buf,
            "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,"
            "%.2f,%.2f\n",
            x.time_s, x.com_m.x(), x.com_m.y(), x.com_velocity_m_s.x(), x.com_velocity_m_s.y(),
            x.dcm_m.x(), x.dcm_m.y(), x.stance_m.x(), x.stance_m.y(),
            x.stance == stride::common::Side::kLeft ? 1 : 0, x.swing_m.x(), x.swing_m.y(),
            x.swing_m.z(), x.landing_target_m.x(), x.landing_target_m.y(),
            x.planned_step_duration_s, x.push_force_n.x(), x.push_force_n.y());
        s += buf;
    }
    return writeText(path, s);
}

bool writeStepsCsv(const SimResult& r, const std::string& path) {
    std::string s =
        "index,stance_left,stance_x_m,stance_y_m,start_s,duration_s,nominal_duration_s,u_x_m,u_y_m,"
        "b_x_real_m,b_y_real_m,b_x_nom_m,b_y_nom_m,length_at_bound,width_at_min,width_at_max,"
        "duration_at_min,duration_at_elapsed,offset_met\n";
    char buf[512];
    for (const StepRecord& x : r.steps) {
        const auto& a = x.hits;
        std::snprintf(
            buf, sizeof buf,
            "%d,%d,%.6f,%.6f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%d,%d,%d,%d,%d\n",
            x.index, x.stance == stride::common::Side::kLeft ? 1 : 0, x.stance_m.x(),
            x.stance_m.y(), x.start_time_s, x.duration_s, x.nominal_duration_s,
            x.landing_local_m.x(), x.landing_local_m.y(), x.realised_offset_m.x(),
            x.realised_offset_m.y(), x.nominal_offset_m.x(), x.nominal_offset_m.y(),
            a.length_at_bound, a.width_at_min, a.width_at_max, a.duration_at_min,
            a.duration_at_elapsed, a.nominal_offset_met);
        s += buf;
    }
    return writeText(path, s);
}

bool writeS7Csv(const std::vector<S7Row>& rows, const std::string& path) {
    std::string s = "theta_deg,max_push_adaptive_n,max_push_fixed_n,max_push_mpc_n\n";
    char buf[128];
    for (const S7Row& r : rows) {
        std::snprintf(buf, sizeof buf, "%.1f,%.1f,%.1f,%.1f\n", r.angle_deg, r.max_force_adaptive_n,
                      r.max_force_fixed_n, r.max_force_mpc_n);
        s += buf;
    }
    return writeText(path, s);
}

bool gnuplotAvailable() {
    return std::system("gnuplot --version > /dev/null 2>&1") == 0;
}

bool plotS6(const std::string& dir) {
    // Fig. 2: footprints (red left, green right), CoM (magenta dashed), DCM (cyan dashed).
    const std::string top = R"(set datafile separator ','
set terminal pngcairo size 1400,600 font ',10'
set output 's6_footprints.png'
set multiplot layout 1,2 title 'S6: 1 m/s, 325 N for 0.1 s to the right at t = 1.4 s (LIPM, Table I)'
set xlabel 'x [m]'; set ylabel 'y [m]'; set grid; set key bottom left
do for [m in 'fixed adaptive'] {
  set title (m eq 'fixed' ? '(a) fixed step timing: location adaptation only' : '(b) step location + timing adaptation')
  plot 's6_'.m.'_steps.csv' every ::1 using ($2==1?$3:1/0):4 with points pt 7 ps 1.3 lc rgb 'red' title 'left foot', \
       '' every ::1 using ($2==0?$3:1/0):4 with points pt 7 ps 1.3 lc rgb 'dark-green' title 'right foot', \
       's6_'.m.'_samples.csv' every ::1 using 2:3 with lines dt 2 lw 2 lc rgb 'magenta' title 'CoM', \
       '' every ::1 using 6:7 with lines dt 2 lw 2 lc rgb 'cyan' title 'DCM'
}
unset multiplot
)";
    // Fig. 3: lateral trajectories and swing height, vertical lines at touchdowns.
    const std::string lat = R"(set datafile separator ','
set terminal pngcairo size 1400,800 font ',10'
set output 's6_trajectories.png'
set multiplot layout 2,2 title 'S6 trajectories: left fixed timing, right timing adaptation (vertical lines: touchdowns)'
set grid
do for [m in 'fixed adaptive'] {
  set title 'lateral, '.m; set xlabel 't [s]'; set ylabel 'y [m]'; set key top right
  plot 's6_'.m.'_steps.csv' every ::1 using 5:(-3):(0):(6) with vectors nohead lc rgb 'gray' notitle, \
       's6_'.m.'_samples.csv' every ::1 using 1:3 with lines lw 2 lc rgb 'magenta' title 'CoM y', \
       '' every ::1 using 1:7 with lines lw 2 lc rgb 'cyan' title 'DCM y', \
       '' every ::1 using 1:9 with steps lw 2 lc rgb 'black' title 'stance foot y', \
       '' every ::1 using 1:12 with lines lc rgb 'orange' title 'swing foot y', \
       '' every ::1 using 1:15 with lines dt 3 lc rgb 'blue' title 'landing target u_{T,y}'
}
do for [m in 'fixed adaptive'] {
  set title 'swing foot height, '.m; set ylabel 'z [m]'; set yrange [-0.01:0.17]
  plot 's6_'.m.'_samples.csv' every ::1 using 1:13 with lines lw 2 lc rgb 'orange' title 'swing z'
  set autoscale y
}
unset multiplot
)";
    return runGnuplot(dir, "s6_footprints", top) && runGnuplot(dir, "s6_trajectories", lat);
}

bool plotS7(const std::string& dir) {
    const std::string s = R"(set datafile separator ','
set terminal pngcairo size 900,600 font ',11'
set output 's7_max_push.png'
set title 'S7: maximum recoverable 0.1 s push at the start of a left-stance step (stepping in place)'
set xlabel 'push direction {/Symbol q} [deg] (0 forward, +90 left)'; set ylabel 'max force [N]'
set grid; set key top left; set xtics 15
plot 's7_max_push.csv' every ::1 using 1:2 with linespoints lw 2 pt 7 title 'step location + timing adaptation', \
     '' every ::1 using 1:3 with linespoints lw 2 pt 5 title 'fixed timing (location only)', \
     '' every ::1 using 1:4 with linespoints lw 2 pt 9 title 'preview MPC [13] (1.6 s, fixed timing)'
)";
    return runGnuplot(dir, "s7_max_push", s);
}

}  // namespace stride::lipm_bench
