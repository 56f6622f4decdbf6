#include "IdentifiedUrdf.h"

#include <tinyxml.h>

#include <fstream>
#include <sstream>

namespace RAPTOR {

namespace {

std::string number(double x) {
    std::ostringstream out;
    out.precision(12);
    out << x;
    return out.str();
}

TiXmlElement* find_named(TiXmlElement* robot, const char* tag, const std::string& name) {
    for (TiXmlElement* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
        const char* n = e->Attribute("name");
        if (n && name == n) {
            return e;
        }
    }
    return nullptr;
}

}  // namespace

std::string identified_urdf(const std::string& urdf_path, const IdentifiedChanges& changes) {
    std::ifstream in(urdf_path);
    if (!in) {
        throw RaptorError(urdf_path + ": cannot open the file");
    }
    std::stringstream text;
    text << in.rdbuf();
    TiXmlDocument document;
    document.Parse(text.str().c_str());
    TiXmlElement* robot = document.Error() ? nullptr : document.FirstChildElement("robot");
    if (!robot) {
        throw RaptorError(urdf_path + ": not a URDF (no <robot> element" +
                          (document.Error() ? std::string(": ") + document.ErrorDesc() : "") + ")");
    }
    if (!changes.payload_parent.empty()) {
        if (!find_named(robot, "link", changes.payload_parent)) {
            throw RaptorError(urdf_path + ": no link '" + changes.payload_parent +
                              "' to attach the payload to");
        }
        if (find_named(robot, "link", changes.payload_name) ||
            find_named(robot, "joint", changes.payload_name + "_joint")) {
            throw RaptorError(urdf_path + ": the payload's name '" + changes.payload_name +
                              "' is taken");
        }
        const RigidBodyInertia& p = changes.payload;
        if (!(p.mass > 0.0)) {
            throw RaptorError("identified_urdf: the payload's mass must be positive, got " +
                              number(p.mass));
        }
        TiXmlElement link("link");
        link.SetAttribute("name", changes.payload_name);
        TiXmlElement inertial("inertial");
        TiXmlElement origin("origin");
        origin.SetAttribute("xyz",
                            number(p.com.x()) + " " + number(p.com.y()) + " " + number(p.com.z()));
        origin.SetAttribute("rpy", "0 0 0");
        inertial.InsertEndChild(origin);
        TiXmlElement mass("mass");
        mass.SetAttribute("value", number(p.mass));
        inertial.InsertEndChild(mass);
        TiXmlElement inertia("inertia");
        const Eigen::Matrix3d& I = p.inertia_com;
        inertia.SetAttribute("ixx", number(I(0, 0)));
        inertia.SetAttribute("ixy", number(I(0, 1)));
        inertia.SetAttribute("ixz", number(I(0, 2)));
        inertia.SetAttribute("iyy", number(I(1, 1)));
        inertia.SetAttribute("iyz", number(I(1, 2)));
        inertia.SetAttribute("izz", number(I(2, 2)));
        inertial.InsertEndChild(inertia);
        link.InsertEndChild(inertial);
        robot->InsertEndChild(link);
        TiXmlElement joint("joint");
        joint.SetAttribute("name", changes.payload_name + "_joint");
        joint.SetAttribute("type", "fixed");
        TiXmlElement parent("parent"), child("child");
        parent.SetAttribute("link", changes.payload_parent);
        child.SetAttribute("link", changes.payload_name);
        joint.InsertEndChild(parent);
        joint.InsertEndChild(child);
        robot->InsertEndChild(joint);
    }
    const auto set_dynamics = [&](const std::map<std::string, double>& values,
                                  const char* attribute) {
        for (const auto& [name, value] : values) {
            TiXmlElement* joint = find_named(robot, "joint", name);
            if (!joint) {
                throw RaptorError(urdf_path + ": no joint '" + name + "' to set " + attribute +
                                  " on");
            }
            if (!(value >= 0.0)) {
                throw RaptorError("identified_urdf: joint '" + name + "': " + attribute +
                                  " must be >= 0, got " + number(value));
            }
            TiXmlElement* dynamics = joint->FirstChildElement("dynamics");
            if (!dynamics) {
                dynamics = joint->InsertEndChild(TiXmlElement("dynamics"))->ToElement();
            }
            dynamics->SetAttribute(attribute, number(value));
        }
    };
    set_dynamics(changes.damping, "damping");
    set_dynamics(changes.friction, "friction");
    TiXmlPrinter printer;
    printer.SetIndent("  ");
    document.Accept(&printer);
    return printer.CStr();
}

void write_identified_urdf(const std::string& urdf_path, const IdentifiedChanges& changes,
                           const std::string& out_path) {
    const std::string text = identified_urdf(urdf_path, changes);
    std::ofstream out(out_path);
    if (!out) {
        throw RaptorError(out_path + ": cannot write the file");
    }
    out << text;
}

}  // namespace RAPTOR
