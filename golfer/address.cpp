// The address pose (thesis Sec. 3.1.4): Eq. 3.6 minimised subject to the
// loop closure and the joint ranges, as a nonlinear program for Ipopt.
//
// Variables (24): the 12 rotational coordinates, the pelvis height h, the
// two shoulder-centre offsets (3 each; together Table 3.3's address
// variables), and the club's pose in Ground: face-centre position (3), a
// lie change and a lean about the target-perpendicular axes. The face stays
// square. Constraints (6): each hand's grip point on its grip point of the
// club (lead at K, trail hand_spacing further down the shaft).
//
// Cost: Eq. 3.6 -- face centre at the ball's back at ball-centre height,
// no shaft lean (butt X = face X), trail elbow at its target, shaft at the
// head's lie -- with distances weighted 1e4 m^-2 (1 mm counts as 0.1 rad)
// and the lie term weak (AddressOptions::lie_weight: Table 3.3's posture
// holds a driver flatter than its lie), plus two terms the thesis leaves to
// its genetic search: each hand's grip line runs down the shaft (1 + cos of
// its angle with the shaft-up axis), and a pull toward the guess (Table
// 3.3's angles), which picks the thesis's posture from the remaining family
// of exact solutions.
// Derivatives by central differences, the Lagrangian's Hessian included:
// the family of near-optimal poses makes quasi-Newton updates crawl.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <IpIpoptData.hpp>

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <cmath>

#include "core/input_error.h"
#include "golfer/golfer_internal.h"
#include "golfer/skeleton.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer {
namespace {

using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

constexpr int kNumVars = 24, kNumCons = 6;
constexpr int kH = 12, kLeadAdj = 13, kTrailAdj = 16, kFace = 19, kLie = 22, kLean = 23;
constexpr double kPositionWeight = 1e4, kOffsetWeight = 1.0;
// A golf grip lays the shaft diagonally across palm and fingers, from the
// heel pad to the index finger: about 30 deg from the hand's long axis
// toward the thumb, in the palm plane.
constexpr double kGripLineAngle = 0.524;

struct Evaluation {
  double cost;
  std::array<double, kNumCons> g;
  // For reporting.
  Transform X_GLeadHand, X_GTrailHand, X_GK;
  Vec3 face, butt;
  double lie, lean;
};

class AddressProblem : public Ipopt::TNLP {
public:
  AddressProblem(const GolferParams& gp, const shaft::ClubGeometry& club, const AddressOptions& o,
                 const AddressPose& guess)
      : m_gp(gp), m_club(club), m_o(o), m_guess(guess) {}

  std::array<double, kNumCoords> coords(const double* x) const {
    std::array<double, kNumCoords> q{};
    for (int c = 1; c < kNumCoords; ++c) q[c] = x[c - 1];
    return q;
  }

  Evaluation evaluate(const double* x) const {
    Adjustments adj;
    adj.pelvis_height_fraction = x[kH];
    adj.lead_shoulder_offset = Vec3(x[kLeadAdj], x[kLeadAdj + 1], x[kLeadAdj + 2]);
    adj.trail_shoulder_offset = Vec3(x[kTrailAdj], x[kTrailAdj + 1], x[kTrailAdj + 2]);
    const Skeleton sk = buildSkeleton(m_gp.body, adj);
    const auto q = coords(x);
    const auto X_GB = forwardKinematics(sk, q);
    Evaluation e;
    e.X_GLeadHand = X_GB[kLeadHand];
    e.X_GTrailHand = X_GB[kTrailHand];
    const Rotation R_GH(SimTK::BodyRotationSequence, x[kLean], SimTK::ZAxis, x[kLie], SimTK::XAxis);
    const Transform X_GH(R_GH, Vec3(x[kFace], x[kFace + 1], x[kFace + 2]));
    e.X_GK = X_GH * ~m_club.X_K_H;
    const Vec3 lead = e.X_GLeadHand * sk.p_LeadHand_Grip;
    const Vec3 trail = e.X_GTrailHand * sk.p_TrailHand_Grip;
    const Vec3 lead_target = e.X_GK.p();
    const Vec3 trail_target = e.X_GK * Vec3(0, -m_club.hand_spacing_m, 0);
    for (int k = 0; k < 3; ++k) {
      e.g[k] = lead[k] - lead_target[k];
      e.g[3 + k] = trail[k] - trail_target[k];
    }
    e.face = X_GH.p();
    e.butt = e.X_GK * m_club.p_KButt;
    const Vec3 shaft_up = e.X_GK.R().y();
    e.lie = std::asin(std::clamp(shaft_up[1], -1.0, 1.0));
    e.lean = std::atan2(e.butt[0] - e.face[0], e.butt[1] - e.face[1]);
    const double ball_back_x = m_o.ball_x_m - m_o.ball_radius_m;
    const double ball_centre_y = m_o.tee_height_m + m_o.ball_radius_m;
    double J = kPositionWeight * (std::pow(e.face[0] - ball_back_x, 2) +
                                  std::pow(e.face[1] - ball_centre_y, 2) +
                                  std::pow(e.butt[0] - e.face[0], 2)) +
               std::pow(q[kTrailElbowFlexExt] - m_o.elbow_target_rad, 2) +
               m_o.lie_weight * std::pow(e.lie - m_club.lie_rad, 2);
    // Each hand's grip line down the shaft.
    const Vec3 d_hand(0, -std::cos(kGripLineAngle), std::sin(kGripLineAngle));
    J += m_o.grip_line_weight * (2.0 + SimTK::dot(e.X_GLeadHand.R() * d_hand, shaft_up) +
                        SimTK::dot(e.X_GTrailHand.R() * d_hand, shaft_up));
    for (int c = 1; c < kNumCoords; ++c) J += m_o.table33_weight * std::pow(q[c] - m_guess.q[c], 2);
    J += kOffsetWeight * ((adj.lead_shoulder_offset).normSqr() + adj.trail_shoulder_offset.normSqr() +
                          std::pow(x[kH] - 0.5, 2));
    e.cost = J;
    return e;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                    Ipopt::Index& nnz_h, IndexStyleEnum& style) override {
    n = kNumVars;
    m = kNumCons;
    nnz_jac = kNumVars * kNumCons;
    nnz_h = kNumVars * (kNumVars + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    const auto& table = jointTable();
    for (int c = 1; c < kNumCoords; ++c) {
      xl[c - 1] = table[c].min;
      xu[c - 1] = table[c].max;
    }
    xl[kH] = m_o.pelvis_height_min;
    xu[kH] = m_o.pelvis_height_max;
    for (int k = 0; k < 6; ++k) {
      xl[kLeadAdj + k] = -m_o.max_shoulder_adjust_m;
      xu[kLeadAdj + k] = m_o.max_shoulder_adjust_m;
    }
    for (int k = 0; k < 3; ++k) {
      xl[kFace + k] = -3.0;
      xu[kFace + k] = 3.0;
    }
    xl[kLie] = xl[kLean] = -0.6;
    xu[kLie] = xu[kLean] = 0.6;
    for (int k = 0; k < kNumCons; ++k) gl[k] = gu[k] = 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    for (int c = 1; c < kNumCoords; ++c) x[c - 1] = m_guess.q[c];
    x[kH] = m_guess.pelvis_height_fraction;
    const Vec3 l = toSimTK(m_guess.lead_shoulder_offset_InTorso_m), t = toSimTK(m_guess.trail_shoulder_offset_InTorso_m);
    for (int k = 0; k < 3; ++k) {
      x[kLeadAdj + k] = l[k];
      x[kTrailAdj + k] = t[k];
    }
    // The club hangs from the lead hand's grip point, square, unleaned.
    for (int k = 0; k < 3; ++k) x[kFace + k] = 0.0;
    x[kLie] = x[kLean] = 0.0;
    const Evaluation e = evaluate(x);
    const Vec3 p_lead = e.X_GLeadHand * buildSkeleton(m_gp.body, {}).p_LeadHand_Grip;
    const Vec3 face = p_lead - (~m_club.X_K_H).p();
    for (int k = 0; k < 3; ++k) x[kFace + k] = face[k];
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = evaluate(x).cost;
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    std::array<double, kNumVars> xx;
    std::copy(x, x + n, xx.begin());
    for (int i = 0; i < n; ++i) {
      const double h = kStep, x0 = xx[i];
      xx[i] = x0 + h;
      const double fp = evaluate(xx.data()).cost;
      xx[i] = x0 - h;
      const double fm = evaluate(xx.data()).cost;
      xx[i] = x0;
      grad[i] = (fp - fm) / (2 * h);
    }
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Evaluation e = evaluate(x);
    std::copy(e.g.begin(), e.g.begin() + m, g);
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int r = 0; r < m; ++r)
        for (int c = 0; c < n; ++c) {
          iRow[r * n + c] = r;
          jCol[r * n + c] = c;
        }
      return true;
    }
    std::array<double, kNumVars> xx;
    std::copy(x, x + n, xx.begin());
    for (int c = 0; c < n; ++c) {
      const double h = kStep, x0 = xx[c];
      xx[c] = x0 + h;
      const auto gp = evaluate(xx.data()).g;
      xx[c] = x0 - h;
      const auto gm = evaluate(xx.data()).g;
      xx[c] = x0;
      for (int r = 0; r < m; ++r) values[r * n + c] = (gp[r] - gm[r]) / (2 * h);
    }
    return true;
  }
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool, Ipopt::Index,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      int k = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    std::array<double, kNumVars> xx;
    std::copy(x, x + n, xx.begin());
    const auto lagrangian = [&]() {
      const Evaluation e = evaluate(xx.data());
      double L = obj_factor * e.cost;
      for (int r = 0; r < m; ++r) L += lambda[r] * e.g[r];
      return L;
    };
    const double h = kHessianStep;
    const double L0 = lagrangian();
    int k = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j, ++k) {
        const double xi = xx[i], xj = xx[j];
        if (i == j) {
          xx[i] = xi + h;
          const double Lp = lagrangian();
          xx[i] = xi - h;
          const double Lm = lagrangian();
          xx[i] = xi;
          values[k] = (Lp - 2 * L0 + Lm) / (h * h);
          continue;
        }
        double sum = 0;
        for (int si : {1, -1})
          for (int sj : {1, -1}) {
            xx[i] = xi + si * h;
            xx[j] = xj + sj * h;
            sum += si * sj * lagrangian();
          }
        xx[i] = xi;
        xx[j] = xj;
        values[k] = sum / (4 * h * h);
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    m_x.assign(x, x + n);
    m_status = status;
    m_iterations = data ? data->iter_count() : 0;
  }

  std::vector<double> m_x;
  Ipopt::SolverReturn m_status = Ipopt::INTERNAL_ERROR;
  int m_iterations = 0;

private:
  static constexpr double kStep = 1e-6, kHessianStep = 1e-4;
  GolferParams m_gp;
  shaft::ClubGeometry m_club;
  AddressOptions m_o;
  AddressPose m_guess;
};

// Ipopt may stop at its acceptable level with the loop open by ~1e-8 m;
// a few minimum-norm Gauss-Newton steps on the closure alone (the cost
// barely moves) bring it to round-off.
void polishClosure(AddressProblem& problem, std::vector<double>& x) {
  std::vector<double> jac(kNumCons * kNumVars);
  for (int iter = 0; iter < 4; ++iter) {
    const Evaluation e = problem.evaluate(x.data());
    double err = 0;
    for (double v : e.g) err = std::max(err, std::abs(v));
    if (err < 1e-13) return;
    problem.eval_jac_g(kNumVars, x.data(), true, kNumCons, 0, nullptr, nullptr, jac.data());
    SimTK::Matrix J(kNumCons, kNumVars);
    for (int r = 0; r < kNumCons; ++r)
      for (int c = 0; c < kNumVars; ++c) J(r, c) = jac[r * kNumVars + c];
    SimTK::Vector g(kNumCons);
    for (int r = 0; r < kNumCons; ++r) g[r] = e.g[r];
    const SimTK::Matrix JJt = J * ~J;
    SimTK::FactorLU lu(JJt);
    SimTK::Vector y;
    lu.solve(g, y);
    const SimTK::Vector dx = ~J * y;
    for (int c = 0; c < kNumVars; ++c) x[c] -= dx[c];
  }
}

}  // namespace

AddressPose solveAddress(const GolferParams& gp, const shaft::ClubModel& club,
                         const AddressOptions& o, const AddressPose& guess) {
  validateGolfer(gp);
  if (!(o.tee_height_m >= 0 && o.tee_height_m <= 0.2))
    throw InputError("address: tee height must be in [0, 0.2] m");
  if (!(o.pelvis_height_min > 0.2 && o.pelvis_height_min <= o.pelvis_height_max &&
        o.pelvis_height_max < 0.7))
    throw InputError("address: pelvis height bounds must satisfy 0.2 < min <= max < 0.7");
  for (double w : {o.lie_weight, o.grip_line_weight, o.table33_weight})
    if (!(w >= 0.0 && w <= 100.0))
      throw InputError("address: lie_weight, grip_line_weight and table33_weight must be in [0, 100]");
  // Debian's sequential MUMPS (Ipopt's linear solver) keeps global state:
  // one address solve at a time.
  static std::mutex ipopt_mutex;
  const std::lock_guard<std::mutex> lock(ipopt_mutex);
  const auto t0 = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<AddressProblem> problem = new AddressProblem(gp, club.geometry(), o, guess);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", std::getenv("GOLFDRIVE_IPOPT_PRINT") ? 5 : 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-11);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("address: Ipopt failed to initialise");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);

  AddressPose pose;
  if (problem->m_x.size() != static_cast<size_t>(kNumVars)) {
    pose.status = "Ipopt returned no solution (status " + std::to_string(int(status)) + ")";
    return pose;
  }
  polishClosure(*problem, problem->m_x);
  const double* x = problem->m_x.data();
  const Evaluation e = problem->evaluate(x);
  pose.q = problem->coords(x);
  pose.pelvis_height_fraction = x[kH];
  pose.lead_shoulder_offset_InTorso_m = {x[kLeadAdj], x[kLeadAdj + 1], x[kLeadAdj + 2]};
  pose.trail_shoulder_offset_InTorso_m = {x[kTrailAdj], x[kTrailAdj + 1], x[kTrailAdj + 2]};
  // Hand-on-grip frames from the solved pose: the lead hand carries K where
  // it is; the trail hand's weld frame sits on the club's trail grip point.
  pose.X_LeadHand_K = toPlain(~e.X_GLeadHand * e.X_GK);
  pose.X_TrailHand_T =
      toPlain(~e.X_GTrailHand * e.X_GK * Transform(Vec3(0, -club.geometry().hand_spacing_m, 0)));
  pose.p_GFaceCentre_m = toPlain(e.face);
  pose.p_GButt_m = toPlain(e.butt);
  pose.p_GBallCentre_m = {o.ball_x_m, o.tee_height_m + o.ball_radius_m, e.face[2]};
  pose.lie_rad = e.lie;
  pose.shaft_lean_rad = e.lean;
  pose.cost = e.cost;
  double err = 0;
  for (int k = 0; k < 2; ++k)
    err = std::max(err, Vec3(e.g[3 * k], e.g[3 * k + 1], e.g[3 * k + 2]).norm());
  pose.closure_error_m = err;
  pose.iterations = problem->m_iterations;
  pose.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  pose.status = pose.converged ? "converged" : "Ipopt status " + std::to_string(int(status));
  pose.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pose;
}

}  // namespace golfdrive::golfer
