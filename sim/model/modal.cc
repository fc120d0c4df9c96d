#include "sim/model/modal.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

constexpr double kTwoPi = 2.0 * units::kPi;
const char* const kDirectionNames[6] = {"x translation", "y translation", "z translation", "rx tilt", "ry tilt", "rz rotation"};

// Unit rigid motion of the platform alone along each pivot direction, in generalized speeds: the
// platform's speeds are [w; v] in its inboard frame F (pivot_motion maps them to the pivot in B).
Eigen::Matrix<double, Eigen::Dynamic, 6> platformMotion(const Linearization& lin) {
  const Eigen::Index n = lin.stiffness.rows();
  Eigen::Matrix<double, Eigen::Dynamic, 6> r = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
  // pivot_motion's platform block P (6×6) is invertible (a rotation per half): r_d = P⁻¹·e_d.
  const Eigen::Matrix<double, 6, 6> P = lin.pivot_motion.leftCols<6>();
  r.topRows<6>() = P.inverse();
  return r;
}

// "x translation with ry tilt": the dominant component of the pivot's motion (rotations weighed
// by `length`), and the next one when it is at least a third of it.
std::string nameOf(const kinematics::Vector6d& pivot, double length) {
  kinematics::Vector6d weighed = pivot.cwiseAbs();
  weighed.tail<3>() *= length;
  Eigen::Index first = 0, second = 0;
  weighed.maxCoeff(&first);
  kinematics::Vector6d rest = weighed;
  rest[first] = 0.0;
  const double next = rest.maxCoeff(&second);
  std::string name = kDirectionNames[first];
  if (next >= weighed[first] / 3.0) {
    std::string other = kDirectionNames[second];
    other = other.substr(0, other.find(' ') + 1) + (second < 3 ? "shift" : other.substr(other.find(' ') + 1));
    name += " with " + other;
  }
  return name;
}

// The rigid motion of every body with the base along each pivot direction, rotations about the
// pivot: the base-motion influence vectors (about B's origin) with the translation a rotation
// about the origin gives the pivot taken back out (ω × (p − c) = ω × p − ω × c).
Eigen::Matrix<double, Eigen::Dynamic, 6> baseMotionAboutPivot(const Linearization& lin) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> r = lin.base_motion;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d shift = Eigen::Vector3d::Unit(k).cross(lin.pivot);  // ω × c for ω = e_k
    for (int j = 0; j < 3; ++j) r.col(3 + k) -= shift[j] * lin.base_motion.col(j);
  }
  return r;
}

// Each body's motion and energy in `shape`, and how a body moves.
std::vector<BodyInMode> bodiesIn(const Linearization& lin, const Eigen::VectorXd& shape) {
  std::vector<BodyInMode> out;
  for (const Linearization::Body& b : lin.bodies) {
    BodyInMode m;
    m.motion = b.motion * shape;
    const Eigen::Vector3d v = m.motion.head<3>(), w = m.motion.tail<3>();
    const Eigen::Vector3d v_com = v + w.cross(b.p_origin_com);
    const double energy = 0.5 * (b.mass * v_com.squaredNorm() + w.dot(b.central_inertia * w));
    m.energy = 2.0 * energy;  // of ½φᵀMφ = ½
    if (energy > 0.0) {
      const Eigen::Vector3d axis = b.R_BF.col(2);
      const Eigen::Vector3d w_axis = w.dot(axis) * axis;
      m.turning = 0.5 * w_axis.dot(b.central_inertia * w_axis) / energy;
      m.sliding = 0.5 * b.mass * std::pow(v_com.dot(axis), 2) / energy;
    }
    out.push_back(m);
  }
  return out;
}

// "legs 1, 3, 5" or "all legs".
std::string legList(const std::vector<int>& legs) {
  if (legs.size() == 6) return "all legs";
  std::string s = legs.size() == 1 ? "leg " : "legs ";
  for (std::size_t k = 0; k < legs.size(); ++k) s += (k > 0 ? ", " : "") + std::to_string(legs[k] + 1);
  return s;
}

// Which bodies move and how, the largest shares first: the platform, then per kind of leg body
// and way of moving the legs whose body of that kind holds at least a tenth of the largest.
std::string describe(const Linearization& lin, const std::vector<BodyInMode>& bodies) {
  struct Part {
    std::string what;
    double energy = 0.0;
    std::vector<int> legs;
    double largest = 0.0;
  };
  std::vector<Part> parts;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Linearization::Body& body = lin.bodies[b];
    const BodyInMode& m = bodies[b];
    const std::string what = body.leg < 0 ? std::string("platform") : body.name + "s " + m.how();
    auto it = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.what == what; });
    if (it == parts.end()) {
      parts.push_back({what, 0.0, {}, 0.0});
      it = parts.end() - 1;
    }
    it->energy += m.energy;
    it->largest = std::max(it->largest, m.energy);
  }
  for (Part& p : parts)
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Linearization::Body& body = lin.bodies[b];
      if (body.leg >= 0 && p.what == body.name + "s " + bodies[b].how() && bodies[b].energy >= 0.1 * p.largest)
        p.legs.push_back(body.leg);
    }
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.energy > b.energy; });
  std::string s;
  for (const Part& p : parts) {
    if (p.energy < 0.005 && !s.empty()) continue;  // below half a percent, unless nothing else moves
    s += (s.empty() ? "" : "; ") + p.what + " " + formatNumber(100.0 * p.energy, 3) + " %" +
         (p.legs.empty() ? "" : " (" + legList(p.legs) + ")");
  }
  return s;
}

}  // namespace

const char* BodyInMode::how() const {
  const double swaying = 1.0 - turning - sliding;
  return turning >= sliding && turning >= swaying ? "turning" : sliding >= swaying ? "sliding" : "swaying";
}

ModalAnalysis modalAnalysis(const Linearization& lin, double length) {
  const Eigen::Index n = lin.stiffness.rows();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(lin.stiffness, lin.mass,
                                                                     Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw std::runtime_error("the modal eigenproblem did not converge");
  const Eigen::VectorXd& lambda = solver.eigenvalues();
  if (!(lambda.minCoeff() > 0.0))
    throw UnstableEquilibrium("the tangent stiffness is not positive definite (smallest eigenvalue " +
                              formatNumber(lambda.minCoeff()) + "): the equilibrium is unstable");
  ModalAnalysis a;
  a.asymmetry = lin.asymmetry;
  a.pivot_motion = lin.pivot_motion;
  a.base_motion = lin.base_motion;
  const Eigen::MatrixXd& Phi = solver.eigenvectors();
  a.orthonormality_error = (Phi.transpose() * lin.mass * Phi - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff();
  a.bodies = lin.bodies;
  const Eigen::Matrix<double, Eigen::Dynamic, 6> r_platform = platformMotion(lin);
  const Eigen::Matrix<double, Eigen::Dynamic, 6> Mr_platform = lin.mass * r_platform;
  a.platform_total_mass = (r_platform.transpose() * Mr_platform).diagonal();
  const Eigen::Matrix<double, Eigen::Dynamic, 6> r = baseMotionAboutPivot(lin);
  const Eigen::Matrix<double, Eigen::Dynamic, 6> Mr = lin.mass * r;
  a.total_mass = (r.transpose() * Mr).diagonal();
  const Eigen::Matrix<double, Eigen::Dynamic, 6> M_base = lin.mass * lin.base_motion;
  const auto weighed = [&](const Eigen::VectorXd& shape) {
    kinematics::Vector6d w = (lin.pivot_motion * shape).cwiseAbs();
    w.tail<3>() *= length;
    return w;
  };
  // The share of a shape's kinetic energy in the platform (the shapes are M-normalised).
  const auto platformEnergy = [&](const Eigen::VectorXd& shape) {
    const Eigen::VectorXd p = shape.head<6>();
    return p.dot(lin.mass.topLeftCorner<6, 6>() * p);
  };
  Eigen::MatrixXd shapes = Phi;
  // A pair of equal frequencies (a symmetric layout's x and y) has no preferred basis: turn it so
  // that the first mode carries all of the pair's dominant pivot component and the second none,
  // which keeps both M-orthonormal and names them by their own directions.
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    // Equal to the differencing error of the tangent stiffness (about 1e-8 relative).
    if (!(lambda[i + 1] - lambda[i] <= 1e-6 * lambda[i + 1])) continue;
    // The dominant component, the lowest-numbered of those within 1e-3 of the largest: x and y
    // of a symmetric pair are equal to rounding, and the tie must not decide the order.
    const kinematics::Vector6d sum = weighed(shapes.col(i)) + weighed(shapes.col(i + 1));
    // A pair of the legs' own modes moves the pivot little, but above rounding (a 1e-3 share of
    // platform energy in the symmetric hexapod): turned the same way, its shape columns no longer
    // depend on the solver's basis (measured by --update-golden's tighter re-solve: 0.3 in a
    // normalised shape component when left as solved).
    Eigen::Index d = 0;
    while (sum[d] < (1.0 - 1e-3) * sum.maxCoeff()) ++d;
    const double a_d = (lin.pivot_motion * shapes.col(i))[d], b_d = (lin.pivot_motion * shapes.col(i + 1))[d];
    const double theta = std::atan2(b_d, a_d);
    const Eigen::VectorXd first = std::cos(theta) * shapes.col(i) + std::sin(theta) * shapes.col(i + 1);
    const Eigen::VectorXd second = -std::sin(theta) * shapes.col(i) + std::cos(theta) * shapes.col(i + 1);
    shapes.col(i) = first;
    shapes.col(i + 1) = second;
    ++i;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    Mode mode;
    mode.frequency = std::sqrt(lambda[i]) / kTwoPi;
    mode.shape = shapes.col(i);
    mode.pivot = lin.pivot_motion * mode.shape;
    Eigen::Index dominant = 0;
    weighed(mode.shape).maxCoeff(&dominant);
    if (mode.pivot[dominant] < 0.0) {
      mode.shape = -mode.shape;
      mode.pivot = -mode.pivot;
    }
    mode.effective_mass = (mode.shape.transpose() * Mr).transpose().cwiseAbs2();
    mode.platform_effective_mass = (mode.shape.transpose() * Mr_platform).transpose().cwiseAbs2();
    mode.bodies = bodiesIn(lin, mode.shape);
    mode.description = describe(lin, mode.bodies);
    mode.base_participation = mode.shape.transpose() * M_base;
    // Kinetic energy ½φᵀMφ = ½; M is block diagonal between the platform's tree and the legs'.
    mode.platform_energy = platformEnergy(mode.shape);
    mode.leg_local = mode.platform_energy < Mode::kLegLocal;
    if (mode.leg_local) {
      std::array<double, 6> energy{};
      const Eigen::VectorXd Mphi = lin.mass * mode.shape;
      for (Eigen::Index k = 6; k < n; ++k) energy[std::size_t(lin.leg_of[std::size_t(k)])] += mode.shape[k] * Mphi[k];
      mode.leg = int(std::max_element(energy.begin(), energy.end()) - energy.begin());
      // A leg is named only when it has most of the energy and the mode is not one of equal
      // frequencies, whose basis (and so which leg carries most) is the solver's choice.
      double legs = 0.0;
      for (const double e : energy) legs += e;
      const bool alone = (i == 0 || lambda[i] - lambda[i - 1] > 1e-6 * lambda[i]) &&
                         (i + 1 == n || lambda[i + 1] - lambda[i] > 1e-6 * lambda[i + 1]);
      mode.name = alone && energy[std::size_t(mode.leg)] > 0.5 * legs ? "leg-local, mostly leg " + std::to_string(mode.leg + 1)
                                                                      : std::string("leg-local, several legs");
    } else {
      mode.name = (mode.platformMode() ? "" : "legs, with ") + nameOf(mode.pivot, length);
    }
    a.modes.push_back(std::move(mode));
  }
  return a;
}

double ModalDamping::of(std::size_t index, const Mode& mode) const {
  if (!per_mode.empty()) return per_mode.at(index);
  return kind == Kind::kModal ? ratio : ratio * mode.frequency / reference_frequency;
}

std::vector<double> hingeWeightedRatios(const ModalAnalysis& modal, const Linearization& linearization,
                                        const std::vector<HingeRatio>& hinges, ModalDamping::Kind kind) {
  if (linearization.hinge_stiffness.size() != hinges.size())
    throw std::invalid_argument("hingeWeightedRatios: the linearization has no stiffness per hinge (linearize(step, true))");
  std::vector<double> ratios;
  for (const Mode& mode : modal.modes) {
    double energy = 0.0, weighed = 0.0;
    for (std::size_t h = 0; h < hinges.size(); ++h) {
      const double e = mode.shape.dot(linearization.hinge_stiffness[h] * mode.shape);  // 2 × the strain energy
      const double zeta = kind == ModalDamping::Kind::kModal
                              ? hinges[h].ratio
                              : hinges[h].ratio * mode.frequency / hinges[h].reference_frequency;
      energy += e;
      weighed += zeta * e;
    }
    ratios.push_back(energy > 0.0 ? weighed / energy : 0.0);
  }
  return ratios;
}

Matrix6c complianceAt(const ModalAnalysis& modal, const ModalDamping& damping, double frequency,
                      const Eigen::Vector3d& p_CQ_B) {
  // By virtual power the wrench [F; M_C] at the pivot does the work [F; M_C]ᵀ·(pivot_motion·δx),
  // so its generalized forces are pivot_motionᵀ·[F; M_C]; a force at Q adds the moment p_CQ × F.
  Eigen::Matrix<double, 6, 6> to_pivot = Eigen::Matrix<double, 6, 6>::Identity();
  to_pivot.block<3, 3>(3, 0) << 0, -p_CQ_B.z(), p_CQ_B.y(), p_CQ_B.z(), 0, -p_CQ_B.x(), -p_CQ_B.y(), p_CQ_B.x(), 0;
  const Eigen::Matrix<double, Eigen::Dynamic, 6> G = modal.pivot_motion.transpose() * to_pivot;
  const double w = kTwoPi * frequency;
  Matrix6c H = Matrix6c::Zero();
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    const Mode& mode = modal.modes[i];
    const double wi = kTwoPi * mode.frequency;
    const std::complex<double> denominator(wi * wi - w * w, 2.0 * damping.of(i, mode) * wi * w);
    const Eigen::Matrix<double, 1, 6> in = mode.shape.transpose() * G;
    H += (mode.pivot * in).cast<std::complex<double>>() / denominator;
  }
  return H;
}

Matrix6c transmissibility(const ModalAnalysis& modal, const ModalDamping& damping, double frequency) {
  // Relative to the moving base, M·ẍ + C·ẋ + K·x = −M·r·ẍ_base (r: the base-motion influence
  // vectors); at ω the relative motion is Σ φ_i·(φ_iᵀ·M·r)·ω² / (ω_i² − ω² + 2iζ_iω_iω) per unit
  // base motion, and the absolute motion adds the rigid part r.
  const double w = kTwoPi * frequency;
  Matrix6c H = (modal.pivot_motion * modal.base_motion).cast<std::complex<double>>();
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    const Mode& mode = modal.modes[i];
    const double wi = kTwoPi * mode.frequency;
    const std::complex<double> denominator(wi * wi - w * w, 2.0 * damping.of(i, mode) * wi * w);
    H += (mode.pivot * mode.base_participation).cast<std::complex<double>>() * (w * w) / denominator;
  }
  return H;
}

std::vector<HingeRatio> hingeRatios(const HexapodConfig& config) {
  std::vector<HingeRatio> hinges;
  for (const bool platform : {false, true})
    for (int leg = 0; leg < kinematics::kNumLegs; ++leg) {
      const hinge::HingeDamping& d = (platform ? config.platformHinge(leg) : config.baseHinge(leg)).parameters().damping;
      hinges.push_back({d.dampingRatio(), d.referenceFrequency()});
    }
  return hinges;
}

bool hingeRatiosAlike(const std::vector<HingeRatio>& hinges, ModalDamping::Kind kind) {
  for (const HingeRatio& h : hinges)
    if (h.ratio != hinges.front().ratio ||
        (kind == ModalDamping::Kind::kStiffnessProportional && h.reference_frequency != hinges.front().reference_frequency))
      return false;
  return true;
}

HexapodModes modesWithHingeDamping(ModelWorkspace& workspace, ModalDamping::Kind kind) {
  const CompliantModel& model = workspace.model();
  const std::vector<HingeRatio> hinges = hingeRatios(model.config());
  HexapodModes out;
  out.hinges_alike = hingeRatiosAlike(hinges, kind);
  out.linearization = workspace.linearize(1e-7, !out.hinges_alike);
  out.modal = modalAnalysis(out.linearization, model.geometry().characteristicLength());
  out.damping.kind = kind;
  out.damping.ratio = hinges.front().ratio;
  out.damping.reference_frequency = hinges.front().reference_frequency;
  if (!out.hinges_alike) out.damping.per_mode = hingeWeightedRatios(out.modal, out.linearization, hinges, kind);
  return out;
}

}  // namespace hexbench::sim
