#include "TrajectoryViewer.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "FrameKinematics.h"
#include "MeshFiles.h"
#include "Rnea.h"
#include "SignedDistance.h"
#include "TrajectoryViewerPage.h"  // generated: the page template (TrajectoryViewer.html)

namespace RAPTOR {

namespace {

/// Writes JSON: numbers with 17 significant digits (a double round-trips), null for inf/NaN.
class Json {
  public:
    Json() { out_.precision(17); }
    Json& number(double x) {
        if (std::isfinite(x)) {
            out_ << x;
        } else {
            out_ << "null";
        }
        return *this;
    }
    Json& text(const std::string& s) {
        out_ << '"';
        for (char c : s) {
            switch (c) {
                case '"':
                    out_ << "\\\"";
                    break;
                case '\\':
                    out_ << "\\\\";
                    break;
                case '\n':
                    out_ << "\\n";
                    break;
                case '<':  // never "</script>" inside the page's data block
                    out_ << "\\u003c";
                    break;
                default:
                    if (static_cast<unsigned char>(c) < 0x20) {
                        out_ << ' ';
                    } else {
                        out_ << c;
                    }
            }
        }
        out_ << '"';
        return *this;
    }
    template <typename Vector>
    Json& vector(const Vector& v) {
        out_ << '[';
        for (Eigen::Index k = 0; k < v.size(); k++) {
            if (k > 0) {
                out_ << ',';
            }
            number(v(k));
        }
        out_ << ']';
        return *this;
    }
    Json& raw(const std::string& s) {
        out_ << s;
        return *this;
    }
    std::string str() const { return out_.str(); }

  private:
    std::ostringstream out_;
};

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return "";
    }
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// console_bridge prints urdfdom's messages; the model already loaded from this file, so they
/// are not news here.
class QuietOutput : public console_bridge::OutputHandler {
  public:
    void log(const std::string&, console_bridge::LogLevel, const char*, int) override {}
};

struct Visual {
    int frame = 0;
    Transform origin;
    std::string kind;  // box, cylinder, sphere, mesh, capsule
    Eigen::Vector3d size =
        Eigen::Vector3d::Zero();   // box: full sizes; cylinder: r, length; sphere: r
    std::vector<float> triangles;  // mesh
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();  // capsule
    double radius = 0.0;
    Eigen::Vector4d color = Eigen::Vector4d(1.0, 0.48, 0.0, 1.0);  // RAPTOR orange
};

/// The URDF's <visual> elements, by frame; meshes resolved and read where possible.
std::vector<Visual> urdf_visuals(const Model& model, const ViewerScene& scene,
                                 std::vector<std::string>& warnings,
                                 std::vector<bool>& has_visual) {
    std::vector<Visual> visuals;
    has_visual.assign(model.frames().size(), false);
    const std::string path = scene.urdf_path.empty() ? model.source() : scene.urdf_path;
    const std::string text = read_file(path);
    if (text.empty()) {
        return visuals;
    }
    QuietOutput quiet;
    console_bridge::useOutputHandler(&quiet);
    urdf::ModelInterfaceSharedPtr urdf;
    try {
        urdf = urdf::parseURDF(text);
    } catch (const std::exception&) {
    }
    console_bridge::restorePreviousOutputHandler();
    if (!urdf) {
        return visuals;
    }
    for (const auto& [link_name, link] : urdf->links_) {
        int frame = -1;
        for (size_t f = 0; f < model.frames().size(); f++) {
            if (model.frames()[f].name == link_name) {
                frame = static_cast<int>(f);
            }
        }
        if (frame < 0) {
            continue;
        }
        for (const auto& v : link->visual_array) {
            if (!v || !v->geometry) {
                continue;
            }
            Visual out;
            out.frame = frame;
            const urdf::Pose& o = v->origin;
            out.origin =
                Transform(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                              .normalized()
                              .toRotationMatrix(),
                          Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
            if (v->material && v->material->color.a > 0.0) {
                const urdf::Color& c = v->material->color;
                out.color = Eigen::Vector4d(c.r, c.g, c.b, c.a);
            }
            switch (v->geometry->type) {
                case urdf::Geometry::BOX: {
                    const auto& b = static_cast<const urdf::Box&>(*v->geometry);
                    out.kind = "box";
                    out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
                    break;
                }
                case urdf::Geometry::CYLINDER: {
                    const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
                    out.kind = "cylinder";
                    out.size = Eigen::Vector3d(c.radius, c.length, 0.0);
                    break;
                }
                case urdf::Geometry::SPHERE: {
                    out.kind = "sphere";
                    out.size = Eigen::Vector3d(
                        static_cast<const urdf::Sphere&>(*v->geometry).radius, 0.0, 0.0);
                    break;
                }
                case urdf::Geometry::MESH: {
                    const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
                    std::string tried;
                    const std::string file =
                        resolve_mesh_uri(m.filename, path, scene.package_dirs, &tried);
                    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                    std::string problem;
                    if (file.empty()) {
                        problem = "cannot be resolved (tried " + tried + ")";
                    } else if (file.size() < 4 || (file.substr(file.size() - 4) != ".stl" &&
                                                   file.substr(file.size() - 4) != ".STL")) {
                        problem = "is not an STL file (only STL meshes are drawn)";
                    } else {
                        try {
                            out.triangles = read_stl(file, scale);
                        } catch (const RaptorError& e) {
                            problem = e.what();
                        }
                    }
                    if (!problem.empty()) {
                        warnings.push_back("link '" + link_name + "': mesh '" + m.filename + "' " +
                                           problem + "; a capsule is drawn instead");
                        continue;
                    }
                    out.kind = "mesh";
                    break;
                }
                default:
                    continue;
            }
            has_visual[frame] = true;
            visuals.push_back(std::move(out));
        }
    }
    for (auto& [name, link] : urdf->links_) {  // the tree is valid (the model loaded); unlink
        link->child_links.clear();
        link->child_joints.clear();
    }
    return visuals;
}

/// Capsules along each body's segments (its origin to each child joint and welded frame) for
/// bodies none of whose frames has a visual.
void add_capsules(const Model& model, const std::vector<bool>& has_visual,
                  std::vector<Visual>& visuals) {
    for (int body = -1; body < model.nb(); body++) {
        int body_frame = -1;
        bool drawn = false;
        for (size_t f = 0; f < model.frames().size(); f++) {
            const Frame& frame = model.frames()[f];
            if (frame.body == body) {
                drawn = drawn || has_visual[f];
                if (body_frame < 0 || (body >= 0 && frame.name == model.body_names()[body])) {
                    body_frame = static_cast<int>(f);
                }
            }
        }
        if (drawn || body_frame < 0) {
            continue;
        }
        const std::vector<Eigen::Vector3d> ends = model.segment_ends(body);
        // The capsule is given in the body frame's own coordinates.
        const Transform to_frame = model.frames()[body_frame].placement.inverse();
        bool any = false;
        for (const Eigen::Vector3d& end : ends) {
            if (end.norm() < 1e-6) {
                continue;
            }
            Visual capsule;
            capsule.frame = body_frame;
            capsule.kind = "capsule";
            capsule.from = to_frame.act(Eigen::Vector3d::Zero());
            capsule.to = to_frame.act(end);
            capsule.radius = 0.035;
            visuals.push_back(capsule);
            any = true;
        }
        if (!any) {
            Visual ball;
            ball.frame = body_frame;
            ball.kind = "sphere";
            ball.origin = to_frame;
            ball.size = Eigen::Vector3d(0.04, 0.0, 0.0);
            visuals.push_back(ball);
        }
    }
}

void check_samples(const Model& model, const ViewerSamples& s) {
    const size_t K = static_cast<size_t>(s.t.size());
    if (K == 0) {
        throw RaptorError("write_trajectory_html: no samples");
    }
    check_size("write_trajectory_html", "samples.q", static_cast<Eigen::Index>(s.q.size()),
               static_cast<Eigen::Index>(K));
    for (const auto* list : {&s.q_d, &s.q_dd}) {
        if (!list->empty()) {
            check_size("write_trajectory_html", "samples.q_d / q_dd",
                       static_cast<Eigen::Index>(list->size()), static_cast<Eigen::Index>(K));
        }
    }
    for (size_t k = 0; k < K; k++) {
        check_size("write_trajectory_html", "samples.q[" + std::to_string(k) + "]", s.q[k].size(),
                   model.nv());
        check_finite("write_trajectory_html", "samples.q[" + std::to_string(k) + "]", s.q[k]);
        if (k > 0 && !(s.t(k) >= s.t(k - 1))) {
            throw RaptorError("write_trajectory_html: samples.t is not increasing at " +
                              std::to_string(k));
        }
    }
}

}  // namespace

bool trajectory_viewer_available() {
#ifdef RAPTOR_THREE_JS_DIR
    return !read_file(std::string(RAPTOR_THREE_JS_DIR) + "/three.min.js").empty();
#else
    return false;
#endif
}

ViewerSamples sample_trajectory(Trajectories& trajectory, const VecX& z) {
    trajectory.compute(z, false, false);
    ViewerSamples s;
    s.t = trajectory.tspan;
    for (int i = 0; i < trajectory.N; i++) {
        s.q.push_back(trajectory.q(i));
        s.q_d.push_back(trajectory.q_d(i));
        s.q_dd.push_back(trajectory.q_dd(i));
    }
    return s;
}

ViewerResult write_trajectory_html(const std::string& path, const ViewerScene& scene,
                                   const ViewerSamples& samples) {
    ViewerResult result;
    result.path = path;
    if (!scene.model) {
        throw RaptorError("write_trajectory_html: scene.model is null");
    }
    const Model& model = *scene.model;
    check_samples(model, samples);
#ifdef RAPTOR_THREE_JS_DIR
    const std::string three = read_file(std::string(RAPTOR_THREE_JS_DIR) + "/three.min.js");
    const std::string orbit =
        read_file(std::string(RAPTOR_THREE_JS_DIR) + "/examples/js/controls/OrbitControls.js");
#else
    const std::string three, orbit;
#endif
    if (three.empty()) {
        result.skipped = "three.js (Debian libjs-three) was not found when RAPTOR was configured";
        return result;
    }
    const int nv = model.nv(), K = static_cast<int>(samples.t.size());
    const int F = static_cast<int>(model.frames().size());
    const VecX q_lower = scene.q_lower.size() == nv ? scene.q_lower : model.position_lower();
    const VecX q_upper = scene.q_upper.size() == nv ? scene.q_upper : model.position_upper();
    const VecX velocity = scene.velocity.size() == nv ? scene.velocity : model.velocity_limits();
    const VecX torque = scene.torque.size() == nv ? scene.torque : model.effort_limits();
    const int ee = scene.end_effector.empty() ? F - 1 : model.frame_id(scene.end_effector);
    for (const CollisionSphere& s : scene.spheres) {
        model.frame_id(s.frame);  // a clear error for an unknown frame
    }

    std::vector<bool> has_visual;
    std::vector<Visual> visuals = urdf_visuals(model, scene, result.warnings, has_visual);
    add_capsules(model, has_visual, visuals);

    // Poses of every frame at every sample: RAPTOR's forward kinematics.
    std::vector<FrameKinematics> fk;
    fk.reserve(F);
    for (const Frame& frame : model.frames()) {
        fk.emplace_back(scene.model, frame.name);
    }
    Rnea rnea(scene.model);
    const VecX zero = VecX::Zero(nv);
    const Obstacles obstacles(scene.boxes, scene.sphere_obstacles, scene.cylinders);
    Json poses, q, qd, tau, clearance;
    poses.raw("[");
    q.raw("[");
    qd.raw("[");
    tau.raw("[");
    clearance.raw("[");
    for (int k = 0; k < K; k++) {
        const VecX& qk = samples.q[k];
        const VecX& vk = samples.q_d.empty() ? zero : samples.q_d[k];
        const VecX& ak = samples.q_dd.empty() ? zero : samples.q_dd[k];
        rnea.compute(qk, vk, ak);
        const char* sep = k > 0 ? "," : "";
        q.raw(sep).vector(qk);
        qd.raw(sep).vector(vk);
        tau.raw(sep).vector(rnea.tau);
        poses.raw(sep).raw("[");
        for (int f = 0; f < F; f++) {
            fk[f].compute(qk, false);
            const Eigen::Quaterniond r(fk[f].rotation);
            Eigen::VectorXd pose(7);
            pose << fk[f].position, r.x(), r.y(), r.z(), r.w();
            poses.raw(f > 0 ? "," : "").vector(pose);
        }
        poses.raw("]");
        if (!obstacles.empty()) {
            double best = std::numeric_limits<double>::infinity();
            std::string pair;
            for (const CollisionSphere& s : scene.spheres) {
                const FrameKinematics& at = fk[model.frame_id(s.frame)];
                const Eigen::Vector3d c = at.rotation * s.center + at.position;
                for (int o = 0; o < obstacles.size(); o++) {
                    const double d = obstacles.signed_distance(o, c) - s.radius;
                    if (d < best) {
                        best = d;
                        pair = s.name + " vs " + obstacles.name(o);
                    }
                }
            }
            clearance.raw(sep).raw("[").number(best).raw(",").text(pair).raw("]");
        }
    }
    poses.raw("]");
    q.raw("]");
    qd.raw("]");
    tau.raw("]");
    clearance.raw("]");

    Json data;
    data.raw("{\"title\":").text(scene.title).raw(",\"robot\":").text(model.name());
    data.raw(",\"t\":").vector(samples.t);
    data.raw(",\"joints\":[");
    for (int j = 0; j < nv; j++) {
        data.raw(j > 0 ? "," : "").text(model.joint_names()[j]);
    }
    data.raw("],\"q\":").raw(q.str()).raw(",\"qd\":").raw(qd.str()).raw(",\"tau\":").raw(tau.str());
    data.raw(",\"limits\":{\"q_lower\":").vector(q_lower).raw(",\"q_upper\":").vector(q_upper);
    data.raw(",\"velocity\":").vector(velocity).raw(",\"torque\":").vector(torque).raw("}");
    data.raw(",\"frames\":[");
    for (int f = 0; f < F; f++) {
        data.raw(f > 0 ? "," : "").text(model.frames()[f].name);
    }
    data.raw("],\"poses\":").raw(poses.str());
    data.raw(",\"ee\":").number(ee);
    data.raw(",\"visuals\":[");
    for (size_t v = 0; v < visuals.size(); v++) {
        const Visual& vis = visuals[v];
        const Eigen::Quaterniond r(vis.origin.R);
        data.raw(v > 0 ? "," : "").raw("{\"frame\":").number(vis.frame);
        data.raw(",\"kind\":").text(vis.kind).raw(",\"pos\":").vector(vis.origin.p);
        data.raw(",\"quat\":").vector(Eigen::Vector4d(r.x(), r.y(), r.z(), r.w()));
        data.raw(",\"size\":").vector(vis.size).raw(",\"color\":").vector(vis.color);
        data.raw(",\"from\":").vector(vis.from).raw(",\"to\":").vector(vis.to);
        data.raw(",\"radius\":").number(vis.radius);
        if (vis.kind == "mesh") {
            data.raw(",\"triangles\":")
                .vector(Eigen::Map<const Eigen::VectorXf>(
                    vis.triangles.data(), static_cast<Eigen::Index>(vis.triangles.size())));
        }
        data.raw("}");
    }
    data.raw("],\"spheres\":[");
    for (size_t s = 0; s < scene.spheres.size(); s++) {
        const CollisionSphere& sphere = scene.spheres[s];
        data.raw(s > 0 ? "," : "").raw("{\"frame\":").number(model.frame_id(sphere.frame));
        data.raw(",\"center\":").vector(sphere.center).raw(",\"radius\":").number(sphere.radius);
        data.raw(",\"name\":").text(sphere.name).raw("}");
    }
    data.raw("],\"boxes\":[");
    for (size_t b = 0; b < scene.boxes.size(); b++) {
        const BoxObstacle& box = scene.boxes[b];
        const Eigen::Quaterniond r(box.rotation);
        data.raw(b > 0 ? "," : "").raw("{\"name\":").text(box.name);
        data.raw(",\"center\":").vector(box.center);
        data.raw(",\"quat\":").vector(Eigen::Vector4d(r.x(), r.y(), r.z(), r.w()));
        data.raw(",\"half\":").vector(box.half_sizes).raw("}");
    }
    data.raw("],\"balls\":[");
    for (size_t b = 0; b < scene.sphere_obstacles.size(); b++) {
        const SphereObstacle& ball = scene.sphere_obstacles[b];
        data.raw(b > 0 ? "," : "").raw("{\"name\":").text(ball.name);
        data.raw(",\"center\":").vector(ball.center).raw(",\"radius\":").number(ball.radius);
        data.raw("}");
    }
    data.raw("],\"cylinders\":[");
    for (size_t b = 0; b < scene.cylinders.size(); b++) {
        const CylinderObstacle& cylinder = scene.cylinders[b];
        const Eigen::Quaterniond r(cylinder.rotation);
        data.raw(b > 0 ? "," : "").raw("{\"name\":").text(cylinder.name);
        data.raw(",\"center\":").vector(cylinder.center);
        data.raw(",\"quat\":").vector(Eigen::Vector4d(r.x(), r.y(), r.z(), r.w()));
        data.raw(",\"radius\":").number(cylinder.radius);
        data.raw(",\"length\":").number(2 * cylinder.half_length).raw("}");
    }
    data.raw("],\"clearance\":").raw(!obstacles.empty() ? clearance.str() : "null");
    data.raw(",\"warnings\":[");
    for (size_t w = 0; w < result.warnings.size(); w++) {
        data.raw(w > 0 ? "," : "").text(result.warnings[w]);
    }
    data.raw("]}");

    Json title;
    title.text(scene.title);
    const std::string plain_title = title.str().substr(1, title.str().size() - 2);
    // The template's markers are filled left to right; what goes in is never scanned again.
    const std::vector<std::pair<std::string, const std::string*>> fills = {
        {"@RAPTOR_TITLE@", &plain_title},
        {"@RAPTOR_THREE@", &three},
        {"@RAPTOR_ORBIT_CONTROLS@", &orbit},
        {"@RAPTOR_DATA@", nullptr}};
    const std::string data_text = data.str();
    const std::string page_template = kTrajectoryViewerPage;
    std::string page;
    page.reserve(page_template.size() + three.size() + orbit.size() + data_text.size());
    size_t at = 0;
    for (;;) {
        const size_t next = page_template.find("@RAPTOR_", at);
        if (next == std::string::npos) {
            page.append(page_template, at, std::string::npos);
            break;
        }
        page.append(page_template, at, next - at);
        bool filled = false;
        for (const auto& [marker, value] : fills) {
            if (page_template.compare(next, marker.size(), marker) == 0) {
                page += value != nullptr ? *value : data_text;
                at = next + marker.size();
                filled = true;
                break;
            }
        }
        if (!filled) {
            throw RaptorError("write_trajectory_html: unknown marker in the page template at " +
                              std::to_string(next));
        }
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) {
        throw RaptorError("write_trajectory_html: cannot write " + path);
    }
    out << page;
    out.close();
    if (!out) {
        throw RaptorError("write_trajectory_html: writing " + path + " failed");
    }
    for (const std::string& w : result.warnings) {
        std::cerr << "viewer: " << w << "\n";
    }
    result.written = true;
    return result;
}

}  // namespace RAPTOR
