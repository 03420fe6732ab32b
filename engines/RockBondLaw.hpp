#pragma once
// The rock bond law (docs/design.md section 4, "The rock law"): a bonded face
// that is one piece of an elastic solid until it cracks, and a cohesive crack
// that softens with a fracture energy until it is broken. It takes the place
// of the paper's BondStrainUpdater and FailureChecker in the engine list
// (never beside them), and its scene has the Collider skip bonded body pairs,
// because the bond carries compression too.
//
// Per bond, with the anchors and normal of BondStrainUpdater (n from body 1
// to body 2), the face is read at four points, its centre +/- the two
// principal half-spreads sqrt(I_k / A) e_k of its area (I_k the face's second
// moments): points of weight A/4 that carry the face's area and both of its
// second moments exactly, so the bond resists its cells' relative rotation
// (bending and twist) like the flat face, as the flat-joint model does with
// its elements (Potyondy 2012). Without that, a mesh of triangles with one
// force per face is a mechanism. At each point, with D = p2 - p1 there,
// the opening u_n = D . n - L0 and the sliding s = D - (D . n) n, over the
// band h (RockBondState::band, the normal distance between the two cells'
// centroids at creation):
//   elastic stresses   sigma0 = Bn u_n / h (tension positive),  tau0 = Bt |s| / h
//   tension cut-off    sigma0 <= sigma_t
//   Mohr-Coulomb       tau0 <= c - tan(phi) min(sigma0, sigma_t)
//   onset ratio        r = max(sigma0 / sigma_t, tau0 / (c - tan(phi) min(sigma0, sigma_t)))
// Softening (each point's damage d, never decreasing): along the present
// direction of loading the traction falls linearly from the envelope at r = 1
// to zero at r = r_f, so that the energy spent per unit area is the
// mixed-mode fracture energy G_c:
//   w = (max(sigma0, 0)^2 / Bn + tau0^2 / Bt) h / 2   energy density per area that damage releases
//   share in sliding  B = (tau0^2 / Bt) h / (2 w)
//   G_c = G_I + (G_II - G_I) B    (Benzeggagh & Kenane 1996 with exponent 1)
//   r_f = G_c r^2 / w,   d(r) = 1 - (r_f - r) / (r (r_f - 1)) for 1 < r < r_f
// which for pure opening is the crack-band rule: the opening at full
// softening is 2 G_I / sigma_t, the strain eps_f = 2 G_I / (sigma_t h).
// Where w at the peak already exceeds G_c (r_f <= 1: a band too wide for the
// stress, which prepare() refuses at zero confinement but heavy confinement
// can reach), the point breaks at its peak and dissipates w, more than G_c.
// Tractions: sigma = (1 - d) sigma0 in tension, sigma0 in compression (a
// crack closes on itself), tau = (1 - d) tau0. A bond whose four points are
// all softened through is broken once none of them is in compression: its
// face is then a contact of the contact law, with the contact's friction mu.
// Until then the closed crack carries its compression, without shear (no
// friction: a limitation). Handed to the contact law while closed, the
// overlap would meet contact springs stiffer than the bond (a face-to-face
// contact has tens of feature pairs) and gain energy it never stored.
//
// Each break records its mechanism: Tension if the cut-off was reached first
// and at least 3/4 of the energy went into opening, Shear if the envelope was
// Mohr-Coulomb and at least 3/4 went into sliding, Mixed otherwise; and, for
// comparison, the paper's mode (the larger strain, u_n / h against |s| / h, at
// the face centre).
//
// Bond forces are computed per bond in parallel and added to the bodies in
// bond order (OrderedReduction): the same bits for any thread count.
#include "scene/Body.hpp"
#include "scene/Bond.hpp"
#include "scene/Engine.hpp"
#include "scene/OrderedReduction.hpp"

#include <vector>

namespace dsem {

// The signs of the two principal half-spreads at each of a face's four
// points: point j sits at the centre + kRockPointSigns[j][0] spread_0 +
// kRockPointSigns[j][1] spread_1 (the explicit law and the static solver alike).
inline constexpr double kRockPointSigns[RockBondState::kPoints][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};

// The law's constants, as the kernel reads them.
struct RockBondConstants {
  double bn = 0, bt = 0;            // Pa per unit band: stiffness per area Bn / h, Bt / h
  double tensileStrength = 0;       // sigma_t, Pa
  double cohesion = 0;              // c, Pa
  double frictionCoefficient = 0;   // tan(phi)
  double fractureEnergyOpening = 0, fractureEnergySliding = 0;  // G_I, G_II, J/m^2
};

// What one point of a face does: its strains and tractions.
struct RockPointResponse {
  double strainNormal = 0, strainTangential = 0;  // u_n / h, |s| / h
  double onsetRatio = 0;        // r
  double damage = 0;            // after this state (>= the damage before)
  double released = 0;          // w, J/m^2 per unit of damage
  double slidingShare = 0;      // B
  bool tensionGoverns = false;  // the cut-off, not Mohr-Coulomb, gives r
  Vec3 traction1 = Vec3::Zero();  // on body 1, Pa
};
RockPointResponse rockPointResponse(const Vec3& D, const Vec3& n, double gap, double band, double damageBefore,
                                    const RockBondConstants& k);

// The damage of the softening law at onset ratio r along a direction with
// full-softening ratio rFinal (0 up to r = 1, 1 from rFinal on).
double rockDamage(double r, double rFinal);

// What one bond does at the bodies' present poses, its state unchanged.
struct RockBondResponse {
  double strainNormal = 0, strainTangential = 0;  // at the face centre
  double worstRatio = 0;                          // the largest r of its points
  bool pressed = false;                           // a point of the face is in compression
  double elasticEnergy = 0;                       // J
  double damage[RockBondState::kPoints] = {0, 0, 0, 0};
  double dissipatedOpening = 0, dissipatedSliding = 0;  // this state's increments, J
  BreakMechanism onset = BreakMechanism::None;          // the first point to reach its envelope, if any now
  Vec3 force1 = Vec3::Zero();                           // on body 1, N
  Vec3 torque1 = Vec3::Zero(), torque2 = Vec3::Zero();  // about each body's centre, N m
};
RockBondResponse rockBondResponse(const Bond& bond, const RockBondState& state, const Body& b1, const Body& b2,
                                  const RockBondConstants& k);

class RockBondLaw : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("bn", normalModulus)("bt", tangentialModulus)("tensile_strength", tensileStrength)("cohesion", cohesion);
    f("friction_angle_deg", frictionAngleDeg)("fracture_energy_opening", fractureEnergyOpening);
    f("fracture_energy_sliding", fractureEnergySliding);
  }

  std::string name() const override { return "RockBondLaw"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;

 public:
  void run(Scene& scene) override;
  // Per body, the sum over its intact bonds of max(Bn, Bt) A / h.
  double stiffnessBound(const Scene& scene) const override;
  void addStiffnessBounds(const Scene& scene, std::vector<double>& perBody) const override;

  // The largest onset ratio r among the intact bonds' points (1 and above:
  // softening), at the bodies' present poses; for progress reports.
  double worstRatio(const Scene& scene) const;
  // The elastic energy the intact bonds hold (J), and the energy the law has
  // dissipated in all bonds, broken ones included (J).
  double elasticEnergy(const Scene& scene) const;
  double dissipatedEnergy(const Scene& scene) const;
  RockBondConstants constants() const;

  double normalModulus = 30e9;        // Bn, Pa: normal stiffness per area Bn / h
  double tangentialModulus = 12e9;    // Bt, Pa
  double tensileStrength = 10e6;      // sigma_t, Pa
  double cohesion = 30e6;             // c, Pa
  double frictionAngleDeg = 40;       // phi, deg
  double fractureEnergyOpening = 50;  // G_I, J/m^2
  double fractureEnergySliding = 500; // G_II, J/m^2

 private:
  void initialiseStates(Scene& scene) const;
  void initialiseState(const Scene& scene, int bond, RockBondState& state) const;
  void checkCrackBands(const Scene& scene) const;
  void breakSoftenedBonds(Scene& scene);
  struct BondTerms {
    Vec3 force1 = Vec3::Zero();
    Vec3 torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
    double stiffness = 0;
    int body1 = -1, body2 = -1;  // body1 -1: broken, nothing to add
    bool breaks = false;         // damage reached 1 this step
  };
  std::vector<BondTerms> terms_;
  OrderedReduction reduction_;
};

// The plane-stress moduli of the regular triangle lattice under this law,
// a = Bt / Bn (docs/design.md, "The rock law"; phi = 1, no erosion):
//   E = 4 a Bn / (1 + 3 a),  nu = (1 - a) / (1 + 3 a).
// An irregular mesh and the erosion of the faces by r move a specimen's
// away from these: an estimate and a scale.
double latticeYoungsModulus(double bn, double bt);
double latticePoissonRatio(double bn, double bt);

// The mechanism of a rock-law break from its state.
BreakMechanism breakMechanism(const RockBondState& state);

}  // namespace dsem
