#include "bodies/constraints/Constraint.hpp"

#include <Eigen/Dense>

#include <sstream>

namespace mps::bodies {

ConstraintTable& constraints()
{
    static ConstraintTable table("rigid-body constraint");
    return table;
}

std::vector<Vector> normalsTo(const Vector& a)
{
    const Vector helper = std::abs(a.x()) < 0.9 ? Vector::UnitX() : Vector::UnitY();
    const Vector u = a.cross(helper).normalized();
    return {u, a.cross(u)};
}

Vector readDirection(const io::Dictionary& dict, const std::string& keyword, int dimension,
                     bool inPlane)
{
    const Vector v = dict.get<Vector>(keyword);
    const int line = dict.entry(keyword).line;
    if (!(v.norm() > 0)) dict.fatal(keyword + " must not be zero", line);
    const Vector a = v.normalized();
    if (dimension == 2)
    {
        const bool ok = inPlane ? std::abs(a.z()) < 1e-9 : std::abs(std::abs(a.z()) - 1) < 1e-9;
        if (!ok)
        {
            std::ostringstream s;
            s << keyword << " (" << v.transpose() << ") contradicts the case's dimension: a 2-D "
              << "body moves in the x-y plane and turns about z, so " << keyword << " must "
              << (inPlane ? "lie in the x-y plane" : "be the z axis");
            dict.fatal(s.str(), line);
        }
    }
    return a;
}

namespace {

/// The rank and an orthonormal basis of the span of vectors.
Eigen::MatrixXd span(const std::vector<Vector>& vectors)
{
    if (vectors.empty()) return Eigen::MatrixXd(3, 0);
    Eigen::MatrixXd A(3, vectors.size());
    for (std::size_t k = 0; k < vectors.size(); ++k) A.col(static_cast<Eigen::Index>(k)) = vectors[k];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU);
    Eigen::Index rank = 0;
    for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k)
        if (svd.singularValues()[k] > 1e-9) ++rank;
    return svd.matrixU().leftCols(rank);
}

} // namespace

Freedom readFreedom(const io::Dictionary& coeffs, const Vector& centre, int dimension)
{
    std::vector<Vector> translations, rotations;
    if (dimension == 2)
    {
        translations.push_back(Vector::UnitZ());
        rotations.push_back(Vector::UnitX());
        rotations.push_back(Vector::UnitY());
    }
    if (coeffs.found("constraints"))
    {
        const io::Dictionary& dict = coeffs.subDict("constraints");
        for (const std::string& name : dict.keys())
        {
            if (!dict.isDict(name))
                dict.fatal("entry " + name + " is not a constraint: each is a dictionary "
                           "{ sixDoFRigidBodyMotionConstraint <word>; ... }",
                           dict.entry(name).line);
            const std::unique_ptr<Constraint> c = constraints().select(
                dict.subDict(name), "sixDoFRigidBodyMotionConstraint", centre, dimension);
            for (const Vector& v : c->fixedTranslations()) translations.push_back(v);
            for (const Vector& v : c->fixedRotations()) rotations.push_back(v);
        }
    }
    Freedom f;
    const Eigen::MatrixXd fixed = span(translations);
    f.translation = Eigen::Matrix3d::Identity() - fixed * fixed.transpose();
    const Eigen::MatrixXd fixedTurns = span(rotations);
    switch (fixedTurns.cols())
    {
    case 0: f.rotation = Freedom::Rotation::free; break;
    case 2:
        f.rotation = Freedom::Rotation::axis;
        f.axis = Vector(fixedTurns.col(0)).cross(Vector(fixedTurns.col(1))).normalized();
        break;
    case 3: f.rotation = Freedom::Rotation::none; break;
    default:
        coeffs.fatal("the constraints leave the body two axes to turn about: give it one axis "
                     "(axis) or none (orientation)",
                     coeffs.entry("constraints").line);
    }
    return f;
}

} // namespace mps::bodies
