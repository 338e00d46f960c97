#include <offline/model_fitting.hpp>

namespace birp::offline {

template Status fit_bimanual_model<2>(const DemonstrationSet&, const FrameLayout&,
                                      const FitOptions&, OfflineModel<2>&, FitReport&);
template Status fit_bimanual_model<3>(const DemonstrationSet&, const FrameLayout&,
                                      const FitOptions&, OfflineModel<3>&, FitReport&);

}  // namespace birp::offline
