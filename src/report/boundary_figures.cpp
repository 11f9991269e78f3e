// The boundary figures (gnuplot): boundary points with slices and a contour map of the fitted
// surface, the physical bound, the acceptable area; report.json's boundary result is in
// boundary_output.cpp.
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "report/boundary_output.h"
#include "report/gnuplot.h"

namespace tumbledock::report {

// This file draws a boundary run: its types are read unqualified.
using namespace tumbledock::boundary;

namespace {

std::string Num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

/// ω_fit with coordinate j at x, coordinate `slice` (≠ j) at fraction t ∈ [0, 1] of its range,
/// the others at their middle; NaN outside the fitted points' box (the fit is not drawn as an
/// extrapolation).
double SliceValue(const boundary::BoundarySpec& b, const BoundaryRun& run, std::size_t j, double x,
                  int slice, double t) {
  const SurfaceFit& fit = *run.fit;
  std::vector<double> z;
  for (std::size_t k = 0; k < b.coordinates.size(); ++k) {
    const boundary::BoundaryCoordinate& c = b.coordinates[k];
    z.push_back(k == j ? x
                       : static_cast<int>(k) == slice ? c.min + t * (c.max - c.min)
                                                       : 0.5 * (c.min + c.max));
  }
  if (!run.InFitBox(z)) return std::numeric_limits<double>::quiet_NaN();
  return PredictSurface(fit.model, fit.coefficients, z);
}

}  // namespace

std::vector<std::string> PlotBoundary(const std::string& directory, const boundary::BoundaryJob& s,
                                      const BoundaryRun& run, std::string* warning) {
  namespace fs = std::filesystem;
  const boundary::BoundarySpec& b = s.boundary;
  const std::size_t D = b.coordinates.size();
  auto write = [&](const std::string& name, const std::string& text) {
    WriteFileAtomically((fs::path(directory) / name).string(), text);
  };
  // Points: coordinates..., omega_crit; censored points at their range end.
  std::ostringstream pts, cens;
  pts << "#";
  for (const boundary::BoundaryCoordinate& c : b.coordinates) pts << " " << c.name;
  pts << " omega_crit_deg_s\n";
  cens << "# coordinates..., spin range end [deg/s] (censored: no sign change in range)\n";
  for (const BoundaryPoint& p : run.points) {
    std::ostringstream& o = p.HasRoot() ? pts : cens;
    if (!p.HasRoot() && !p.error.empty()) continue;
    for (double z : p.coordinates) o << Num(z) << " ";
    o << Num(p.root.root) << "\n";
  }
  write("boundary_points.dat", pts.str());
  write("boundary_censored.dat", cens.str() + "\n");

  const double bound = run.physical_bound_deg_s;
  std::ostringstream gp;
  gp << GnuplotPreamble("boundary figures", 650) << "set key outside right top\n";
  std::vector<std::string> files;
  const int slices = 3;
  const double slice_t[slices] = {0.0, 0.5, 1.0};
  for (std::size_t j = 0; j < D; ++j) {
    const boundary::BoundaryCoordinate& c = b.coordinates[j];
    const int other = D >= 2 ? (j == 0 ? 1 : 0) : -1;
    const std::string pcol = std::to_string(j + 1), wcol = std::to_string(D + 1);
    // Slices of the fitted surface along coordinate j.
    std::string slice_titles[slices];
    if (run.fit) {
      std::ostringstream sl;
      sl << "# " << c.name << ", omega_fit at slices of the other coordinate [deg/s]\n";
      const int m = 101;
      for (int k = 0; k < m; ++k) {
        const double x = c.min + (c.max - c.min) * k / (m - 1.0);
        sl << Num(x);
        for (int q = 0; q < (other >= 0 ? slices : 1); ++q) {
          const double w = SliceValue(b, run, j, x, other, slice_t[q]);
          sl << " " << (std::isfinite(w) ? Num(w) : "NaN");
        }
        sl << "\n";
      }
      write("slice_" + c.name + ".dat", sl.str());
      for (int q = 0; q < slices; ++q) {
        if (other < 0) {
          slice_titles[q] = "fit";
        } else {
          const boundary::BoundaryCoordinate& o = b.coordinates[static_cast<std::size_t>(other)];
          slice_titles[q] = "fit, " + o.name + " = " + Num(o.min + slice_t[q] * (o.max - o.min));
        }
      }
    }
    // Figure 1: ω_crit against coordinate j; the y range holds the physical bound (gnuplot's
    // autoscale stops at the largest point and drew the bound's line over the title).
    double y_top = 1.08 * bound;
    for (const BoundaryPoint& p : run.points) {
      if (p.HasRoot()) y_top = std::max(y_top, 1.05 * p.root.root);
    }
    const std::string f1 = "boundary_" + c.name + ".png";
    gp << "\nset output '" << f1 << "'\n"
       << GnuplotTitle(s.name + ": critical spin against " + c.name) << "set xlabel "
       << GnuplotLiteral(c.name) << " noenhanced\nset ylabel "
       << "'omega_{crit} [deg/s]'\nset yrange [0:" << Num(y_top) << "]\nunset arrow\nunset object\nset arrow from graph 0, first "
       << Num(bound) << " to graph 1, first " << Num(bound)
       << " nohead dt 2 lw 2 lc rgb 'red'\nplot 'boundary_points.dat' using " << pcol << ":" << wcol
       << " with points pt 7 ps 1.3 lc rgb 'black' title 'boundary points (root search)'";
    if (run.fit) {
      for (int q = 0; q < (other >= 0 ? slices : 1); ++q) {
        gp << ", \\\n  'slice_" << c.name << ".dat' using 1:" << q + 2 << " with lines lw 2 title "
           << GnuplotLiteral(slice_titles[q]) << " noenhanced";
      }
    }
    gp << ", \\\n  NaN with lines dt 2 lw 2 lc rgb 'red' title 'H_{max}/λ_{max}(I_C) = "
       << Num(std::round(bound * 100) / 100) << " deg/s'\n";
    files.push_back(f1);

    // Figure 2: acceptable area in the (spin, coordinate j) plane (paper Fig. 9).
    const std::string f2 = "acceptable_" + c.name + ".png";
    gp << "\nset output '" << f2 << "'\n"
       << GnuplotTitle(s.name +
                               ": acceptable area (worst case does not saturate), cf. paper Fig. 9")
       << "set xlabel 'debris spin |w_{DI}| [deg/s]'\nset ylabel " << GnuplotLiteral(c.name)
       << " noenhanced\nunset arrow\nset arrow from first " << Num(bound) << ", graph 0 to first "
       << Num(bound) << ", graph 1 nohead dt 2 lw 2 lc rgb 'red'\n";
    if (b.reference_spin_deg_s) {
      gp << "set arrow from first " << Num(*b.reference_spin_deg_s) << ", graph 0 to first "
         << Num(*b.reference_spin_deg_s) << ", graph 1 nohead dt 4 lw 2 lc rgb 'blue'\n";
    }
    gp << "set yrange [" << Num(c.min) << ":" << Num(c.max) << "]\nset xrange [0:*]\nplot ";
    bool first = true;
    if (run.fit) {
      // The conservative area: below the smallest slice value, as a closed polygon.
      std::ostringstream poly;
      poly << "# spin [deg/s], " << c.name << ": acceptable for every slice (inside the fitted "
              "points' box)\n0 " << Num(c.min) << "\n";
      double x_last = c.min;
      const int m = 101;
      for (int k = 0; k < m; ++k) {
        const double x = c.min + (c.max - c.min) * k / (m - 1.0);
        double w = std::numeric_limits<double>::infinity();
        for (int q = 0; q < (other >= 0 ? slices : 1); ++q) {
          w = std::min(w, SliceValue(b, run, j, x, other, slice_t[q]));
        }
        if (std::isfinite(w)) {
          poly << Num(std::max(0.0, w)) << " " << Num(x) << "\n";
          x_last = x;
        }
      }
      poly << "0 " << Num(x_last) << "\n";
      write("acceptable_" + c.name + ".dat", poly.str());
      gp << "'acceptable_" << c.name << ".dat' using 1:2 with filledcurves closed fs transparent "
         << "solid 0.25 lc rgb 'forest-green' title 'acceptable (all slices)'";
      for (int q = 0; q < (other >= 0 ? slices : 1); ++q) {
        gp << ", \\\n  'slice_" << c.name << ".dat' using " << q + 2 << ":1 with lines lw 2 title "
           << GnuplotLiteral(slice_titles[q]) << " noenhanced";
      }
      first = false;
    }
    gp << (first ? "" : ", \\\n  ") << "'boundary_points.dat' using " << wcol << ":" << pcol
       << " with points pt 7 ps 1.3 lc rgb 'black' title 'boundary points'";
    gp << ", \\\n  NaN with lines dt 2 lw 2 lc rgb 'red' title 'physical bound H_{max}/λ_{max}(I_C)'";
    if (b.reference_spin_deg_s) {
      gp << ", \\\n  NaN with lines dt 4 lw 2 lc rgb 'blue' title "
         << GnuplotLiteral(b.reference_label + ": " + Num(*b.reference_spin_deg_s) + " deg/s")
         << " noenhanced";
    }
    gp << "\nset autoscale\n";
    files.push_back(f2);
  }
  // Contour map over the first two coordinates (the others at their middle).
  if (D >= 2 && run.fit) {
    const boundary::BoundaryCoordinate& c0 = b.coordinates[0];
    const boundary::BoundaryCoordinate& c1 = b.coordinates[1];
    std::ostringstream grid;
    const int m = 41;
    for (int i = 0; i < m; ++i) {
      const double x = c0.min + (c0.max - c0.min) * i / (m - 1.0);
      for (int k = 0; k < m; ++k) {
        const double y = c1.min + (c1.max - c1.min) * k / (m - 1.0);
        std::vector<double> z;
        for (std::size_t q = 0; q < D; ++q) {
          z.push_back(q == 0 ? x : q == 1 ? y : 0.5 * (b.coordinates[q].min + b.coordinates[q].max));
        }
        const double w = run.InFitBox(z) ? PredictSurface(run.fit->model, run.fit->coefficients, z)
                                         : std::numeric_limits<double>::quiet_NaN();
        grid << Num(x) << " " << Num(y) << " " << (std::isfinite(w) ? Num(w) : "NaN") << "\n";
      }
      grid << "\n";
    }
    write("surface_grid.dat", grid.str());
    gp << "\nset output 'boundary_surface.png'\n"
       << GnuplotTitle(s.name + ": fitted omega_{crit} [deg/s] (contours), boundary points")
       << "set xlabel " << GnuplotLiteral(c0.name) << " noenhanced\nset ylabel "
       << GnuplotLiteral(c1.name) << " noenhanced\nunset arrow\n"
       << "set view map\nset contour base\nset cntrparam levels auto 10\nset cntrlabel onecolor "
          "format '%.1f'\nset pm3d at b\nset palette rgbformulae 33,13,10\nset cblabel "
          "'omega_{crit} [deg/s]'\nunset key\n"
       << "splot 'surface_grid.dat' using 1:2:3 with pm3d notitle, \\\n"
       << "  'surface_grid.dat' using 1:2:3 with lines nosurface lc rgb 'black' notitle, \\\n"
       << "  'boundary_points.dat' using 1:2:(0) with points pt 7 ps 1.3 lc rgb 'black' nocontour "
          "notitle\nunset view\nunset contour\nunset pm3d\nset key\n";
    files.push_back("boundary_surface.png");
  }
  gp << "set output\n";
  write("boundary_plots.gp", gp.str());
  *warning = RunGnuplot(directory, "boundary_plots.gp");
  if (!warning->empty()) return {};
  return files;
}

}  // namespace tumbledock::report
