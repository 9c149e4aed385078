// DCM deadband (issue 19 item 1): the part of the DCM's deviation from its limit cycle that the
// planner answers. The fused-angle paper passes its fused angle deviations from the expected limit
// cycle through a smooth deadband (eq. 11) before its feedback mechanisms act, so that the gait's
// own step-to-step scatter is left alone and only larger deviations (a push) are answered. The
// same on the DCM residual (measured minus nominal minus the learned limit cycle, DcmLimitCycle):
// the kid's lateral DCM scatters ~35 mm RMS about its cycle at touchdown while it walks
// undisturbed, and a planner answering all of it keeps the lateral step offset at its bound; a
// push moves the DCM by 50-100 mm, of which a deadband of radius r gives up r.
#pragma once

#include <Eigen/Core>

namespace stride::planning {

struct DcmDeadbandParams {
    bool enabled = false;
    double radius_x_m = 0.0;  ///< sagittal radius r of eq. (11)
    double radius_y_m = 0.0;  ///< lateral radius r of eq. (11)

    template <class V>
    void describe(V& v) {
        v.flag("enabled", enabled,
               "plan on the DCM residual through a smooth deadband (fused-angle paper eq. 11)");
        v.param("radius_x_m", radius_x_m, {0.0, 0.5}, "m", "sagittal deadband radius");
        v.param("radius_y_m", radius_y_m, {0.0, 0.5}, "m", "lateral deadband radius");
    }
};

/// Throws std::invalid_argument naming the field for a negative or non-finite radius.
void validate(const DcmDeadbandParams& p);

class DcmDeadband {
  public:
    explicit DcmDeadband(const DcmDeadbandParams& params = {});
    /// The residual the planner answers: eq. (11) per axis (C1: zero slope at 0, slope 1 and
    /// value |x| - r beyond 2r); the residual itself when disabled.
    Eigen::Vector2d apply(const Eigen::Vector2d& residual_m) const;
    const DcmDeadbandParams& params() const { return params_; }

  private:
    DcmDeadbandParams params_;
};

}  // namespace stride::planning
