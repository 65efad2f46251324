// Jet: a value with its gradient and Hessian in 3 variables (forward-mode second-order automatic
// differentiation), for the derivatives of the APSS potential (apss_curvature.cpp) without
// finite differences. Only the operations the fit needs.
#pragma once
#include <Eigen/Core>

namespace lsgrain {

struct Jet {
    double v = 0;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();

    static Jet constant(double c)
    {
        Jet j;
        j.v = c;
        return j;
    }
    Jet& operator+=(const Jet& o)
    {
        v += o.v, g += o.g, H += o.H;
        return *this;
    }
};

inline Jet operator+(Jet a, const Jet& b) { return a += b; }
inline Jet operator-(Jet a, const Jet& b)
{
    a.v -= b.v, a.g -= b.g, a.H -= b.H;
    return a;
}
inline Jet operator*(double s, Jet a)
{
    a.v *= s, a.g *= s, a.H *= s;
    return a;
}
inline Jet operator*(const Jet& a, const Jet& b)
{
    Jet r;
    r.v = a.v * b.v;
    r.g = a.v * b.g + b.v * a.g;
    r.H = a.v * b.H + b.v * a.H + a.g * b.g.transpose() + b.g * a.g.transpose();
    return r;
}
inline Jet inverse(const Jet& a)  // 1/a
{
    Jet r;
    const double i = 1.0 / a.v;
    r.v = i;
    r.g = -i * i * a.g;
    r.H = -i * i * a.H + 2.0 * i * i * i * a.g * a.g.transpose();
    return r;
}
inline Jet operator/(const Jet& a, const Jet& b) { return a * inverse(b); }

}  // namespace lsgrain
