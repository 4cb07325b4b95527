#include "setup/Shape3D.hpp"

namespace isph
{

const char* kindName(Shape3D::Kind kind)
{
    switch (kind)
    {
    case Shape3D::Kind::box:
        return "box";
    case Shape3D::Kind::tank:
        return "tank";
    case Shape3D::Kind::cylinder:
        return "cylinder";
    case Shape3D::Kind::stl:
        return "stl";
    }
    return "?";
}

} // namespace isph
