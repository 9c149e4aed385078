#include "stride/lcmtypes/checked.hpp"

namespace stride::lcmtypes {

const lcmschema::Schema& schema() {
    static const lcmschema::Schema s = [] {
        lcmschema::Schema sc;
        for (const auto& [name, text] : lcmSources()) sc.addSource(text, name);
        sc.resolve();
        return sc;
    }();
    return s;
}

}  // namespace stride::lcmtypes
