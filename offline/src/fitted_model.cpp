#include <offline/fitted_model.hpp>

namespace birp::offline {

template Status fit_validated_model<2>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<2>&);
template Status fit_validated_model<3>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<3>&);

}  // namespace birp::offline
