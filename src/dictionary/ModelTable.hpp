#pragma once
// Run-time selection of a model, as OpenFOAM's: a family (free-surface
// detector, pressure source, shifting, ...) has one table of its registered
// types, each a name and a constructor that reads the model's coefficients
// from its own sub-dictionary,
//   freeSurface { type densityAndDivergence; densityRatio 0.99; positionDivergence 1.5; }
// New() looks the sub-dictionary up in its parent (system/sphSchemes), reads
// `type`, builds the model and rejects any coefficient the model did not
// read.  An absent sub-dictionary selects the family's default type with
// its default coefficients; a sub-dictionary must name its type; an unknown type is an error with
// file:line that lists the registered ones and the nearest.  The tables are written out in the
// family's own .cpp (a static library drops self-registering objects that nothing references).
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelCoefficients.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace isph
{

template <class Base, class... Args> class ModelTable
{
public:
    using Constructor = std::function<std::unique_ptr<Base>(const ModelCoefficients&, Args...)>;
    struct Type
    {
        std::string name;
        Constructor construct;
    };

    // typeKeyword: the keyword that names the type ("type"; OpenFOAM's LES
    // dictionary calls it "model").
    ModelTable(std::string family, std::string defaultType, std::vector<Type> types,
               std::string typeKeyword = "type")
        : family_(std::move(family)), default_(std::move(defaultType)), types_(std::move(types)),
          typeKeyword_(std::move(typeKeyword))
    {
    }

    const std::string& family() const { return family_; }
    const std::string& defaultType() const { return default_; }

    std::vector<std::string> names() const
    {
        std::vector<std::string> list;
        for (const Type& t : types_)
            list.push_back(t.name);
        return list;
    }

    // A selected model and what was selected, "type (coefficient value, ...)".
    struct Selected
    {
        std::unique_ptr<Base> model;
        std::string summary;
    };

    // The model parent.subDict(family) names, or the default type when the
    // parent has no such entry.
    std::unique_ptr<Base> New(const Dictionary& parent, Args... args) const
    {
        return select(parent, args...).model;
    }

    // The same, with what was selected in *summary (when not null), for the log.
    std::unique_ptr<Base> New(const Dictionary& parent, std::string* summary, Args... args) const
    {
        Selected selected = select(parent, args...);
        if (summary)
            *summary = selected.summary;
        return std::move(selected.model);
    }

    Selected select(const Dictionary& parent, Args... args) const
    {
        if (!parent.found(family_))
        {
            Dictionary empty;
            return build(empty, default_, args...);
        }
        if (!parent.isDict(family_))
            throw FatalError(parent.location(family_) + ": keyword '" + family_ +
                             "': expected a sub-dictionary " + family_ + " { type " + default_ +
                             "; ... } with type one of (" + joined() + ")");
        const Dictionary& dict = parent.subDict(family_);
        if (!dict.found(typeKeyword_))
            throw FatalError(parent.location(family_) + ": " + family_ + ": keyword '" +
                             typeKeyword_ + "' missing: expected one of (" + joined() + ")");
        return build(dict, dict.getWord(typeKeyword_, names()), args...);
    }

    // The model of the given type with the coefficients of `dict`.
    Selected build(const Dictionary& dict, const std::string& type, Args... args) const
    {
        for (const Type& t : types_)
        {
            if (t.name != type)
                continue;
            const ModelCoefficients coefficients(dict, type);
            std::unique_ptr<Base> model = t.construct(coefficients, args...);
            rejectUnknownCoefficients(dict, family_ + " " + typeKeyword_ + " " + type,
                                      coefficients.read(), typeKeyword_);
            return {std::move(model), coefficients.summary()};
        }
        throw FatalError(family_ + ": unknown type '" + type + "': expected one of (" + joined() +
                         ")");
    }

private:
    std::string joined() const
    {
        std::string list;
        for (const Type& t : types_)
            list += (list.empty() ? "" : " ") + t.name;
        return list;
    }

    std::string family_;
    std::string default_;
    std::vector<Type> types_;
    std::string typeKeyword_;
};

} // namespace isph
