#include "lsgrain/levelset/mass_properties.h"

#include <Eigen/Eigenvalues>

namespace lsgrain {

void diagonalise(MassProperties& mp)
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(mp.inertia);
    mp.principalMoments = es.eigenvalues();
    mp.principalAxes = es.eigenvectors();
    if (mp.principalAxes.determinant() < 0.0) mp.principalAxes.col(2) *= -1.0;
}

}  // namespace lsgrain
