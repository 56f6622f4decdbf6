// Model::from_urdf, part 1: reading the file (UTF-8, the joint graph, urdfdom) and the order of
// the builder's steps (detail/ModelBuilder.h).
#include "detail/ModelBuilder.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace RAPTOR {

using namespace detail;

namespace {

/// Collects urdfdom's console_bridge errors, which it reports only on the console, so that they
/// end up in the exception message instead.
class CapturingOutputHandler : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
            errors.push_back(text);
        }
    }
    std::vector<std::string> errors;
};

std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (const auto& part : parts) {
        out += (out.empty() ? "" : "; ") + part;
    }
    return out;
}

}  // namespace

Model ModelBuilder::build() {
    UrdfModel urdf;
    parse(urdf);
    model_.name_ = urdf->getName();
    model_.source_ = path_;
    check_single_tree(*urdf);
    for (const auto& [name, link] : urdf->links_) {
        check_inertial(*link);
    }
    check_mimics(*urdf);
    resolve_locks(*urdf);
    for (const auto& [name, joint] : urdf->joints_) {
        check_joint(*joint);
    }
    add_link(*urdf, *urdf->getRoot(), -1, Transform());
    finish();
    return std::move(model_);
}

void ModelBuilder::parse(UrdfModel& urdf) {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) {
        fail("file does not exist");
    }
    if (!std::filesystem::is_regular_file(path_, ec)) {
        fail("is not a regular file");
    }
    std::ifstream in(path_);
    if (!in) {
        fail("cannot be opened for reading");
    }
    std::stringstream buffer;
    buffer << in.rdbuf();

    check_utf8(buffer.str());
    check_joint_graph(buffer.str());

    // console_bridge's handler is process-wide: serialize parses.
    static std::mutex parse_mutex;
    std::lock_guard<std::mutex> lock(parse_mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
        urdf.model = urdf::parseURDF(buffer.str());
    } catch (const std::exception& e) {
        handler.errors.push_back(e.what());
    }
    console_bridge::restorePreviousOutputHandler();

    // urdfdom returns a model for some bad values (mass="abc" becomes 0) and only logs the
    // error: any logged error fails the load.
    if (!handler.errors.empty()) {
        fail("invalid URDF: " + join(handler.errors));
    }
    if (!urdf.model) {
        fail("invalid URDF (urdfdom returned no model)");
    }
    if (urdf->links_.empty()) {
        fail("no links");
    }
}

void ModelBuilder::check_utf8(const std::string& text) const {
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    const size_t n = text.size();
    for (size_t i = 0; i < n;) {
        const unsigned char c = bytes[i];
        size_t length = 0;
        if (c == 0) {
            fail("a NUL byte at byte " + std::to_string(i) + " (a URDF is UTF-8 text)");
        } else if (c < 0x80) {
            length = 1;
        } else if (c >= 0xC2 && c <= 0xDF) {
            length = 2;
        } else if (c >= 0xE0 && c <= 0xEF) {
            length = 3;
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4;
        }
        bool valid = length > 0 && i + length <= n;
        for (size_t k = 1; valid && k < length; k++) {
            valid = (bytes[i + k] & 0xC0) == 0x80;
        }
        if (!valid) {
            fail("not valid UTF-8 at byte " + std::to_string(i) + " (a URDF is UTF-8 text)");
        }
        i += length;
    }
}

void ModelBuilder::check_joint_graph(const std::string& text) const {
    TiXmlDocument document;
    document.Parse(text.c_str());
    const TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
    if (robot == nullptr) {
        return;
    }
    std::map<std::string, std::pair<std::string, std::string>>
        parent_of;  // child -> (joint, parent)
    for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
         joint = joint->NextSiblingElement("joint")) {
        const char* name = joint->Attribute("name");
        const TiXmlElement* parent = joint->FirstChildElement("parent");
        const TiXmlElement* child = joint->FirstChildElement("child");
        const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
        const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
        if (name == nullptr || parent_link == nullptr || child_link == nullptr) {
            continue;  // urdfdom reports it
        }
        const auto [it, inserted] =
            parent_of.emplace(child_link, std::make_pair(std::string(name), parent_link));
        if (!inserted) {
            fail(std::string("kinematic loop: link '") + child_link +
                 "' is the child of two joints ('" + it->second.first + "' and '" + name +
                 "'); RAPTOR needs a tree");
        }
    }
    for (const auto& [link, joint_and_parent] : parent_of) {
        std::string at = link;
        for (size_t steps = 0; parent_of.count(at) > 0; steps++) {
            if (steps > parent_of.size()) {
                fail("kinematic loop: the joints from link '" + link +
                     "' up to the root lead back to it (joint '" + joint_and_parent.first +
                     "'); RAPTOR needs a tree");
            }
            at = parent_of.at(at).second;
        }
    }
}

}  // namespace RAPTOR
