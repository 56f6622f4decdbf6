#include "Srdf.h"

#include <tinyxml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "RaptorError.h"

namespace RAPTOR {

namespace {

std::string srdf_where(const std::string& source, const TiXmlElement& element) {
    return source + ":" + std::to_string(element.Row()) + ": <" + element.ValueStr() + ">";
}

std::string required_attribute(const std::string& source, const TiXmlElement& element,
                               const char* name) {
    const char* value = element.Attribute(name);
    if (value == nullptr || std::string(value).empty()) {
        throw RaptorError(srdf_where(source, element) + " needs a " + name + " attribute");
    }
    return value;
}

Srdf parse(const std::string& text, const std::string& source) {
    TiXmlDocument document;
    document.Parse(text.c_str());
    if (document.Error()) {
        throw RaptorError(source + ":" + std::to_string(document.ErrorRow()) +
                          ": not valid XML: " + document.ErrorDesc());
    }
    const TiXmlElement* robot = document.RootElement();
    if (robot == nullptr || robot->ValueStr() != "robot") {
        throw RaptorError(source + ": expected a <robot> root element (an SRDF)");
    }
    Srdf srdf;
    srdf.file = source;
    if (robot->Attribute("name") != nullptr) {
        srdf.robot_name = robot->Attribute("name");
    }
    for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e != nullptr;
         e = e->NextSiblingElement("disable_collisions")) {
        srdf.disabled_collisions.allow(required_attribute(source, *e, "link1"),
                                       required_attribute(source, *e, "link2"));
    }
    for (const TiXmlElement* g = robot->FirstChildElement("group_state"); g != nullptr;
         g = g->NextSiblingElement("group_state")) {
        const std::string key =
            required_attribute(source, *g, "group") + "/" + required_attribute(source, *g, "name");
        auto& values = srdf.group_states[key];
        for (const TiXmlElement* j = g->FirstChildElement("joint"); j != nullptr;
             j = j->NextSiblingElement("joint")) {
            const std::string joint = required_attribute(source, *j, "name");
            const std::string text_value = required_attribute(source, *j, "value");
            std::istringstream in(text_value);
            double value = 0.0;
            in >> value;
            if (in.fail() || !in.eof() || !std::isfinite(value)) {
                throw RaptorError(srdf_where(source, *j) + ": joint '" + joint + "' value '" +
                                  text_value + "' is not a finite number");
            }
            values[joint] = value;
        }
    }
    for (const TiXmlElement* g = robot->FirstChildElement("group"); g != nullptr;
         g = g->NextSiblingElement("group")) {
        const TiXmlElement* chain = g->FirstChildElement("chain");
        if (chain != nullptr) {
            srdf.chains[required_attribute(source, *g, "name")] = {
                required_attribute(source, *chain, "base_link"),
                required_attribute(source, *chain, "tip_link")};
        }
    }
    return srdf;
}

}  // namespace

void Srdf::check_links(const Model& model) const {
    for (const auto& [a, b] : disabled_collisions.pairs()) {
        for (const std::string& link : {a, b}) {
            bool found = false;
            for (const Frame& frame : model.frames()) {
                found = found || frame.name == link;
            }
            if (!found) {
                throw RaptorError(file + ": <disable_collisions> names link '" + link +
                                  "', which " + model.source() + " does not have");
            }
        }
    }
}

Srdf read_srdf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw RaptorError(path + ": cannot open the SRDF file");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), path);
}

Srdf parse_srdf(const std::string& text, const std::string& source) {
    return parse(text, source);
}

}  // namespace RAPTOR
