#pragma once

// Private to idl/ (and its unit tests): the generated C types and their conversion to and from the
// C++ messages. Users of rmpd::idl go through Reader<M>/Writer<M> and never include this.

#include <cstdint>
#include <vector>

#include "idl/Messages.h"
#include "idl/rmpd.h"

namespace rmpd::wire {

/** Sizes beyond which a wire sample is rejected as absurd before anything is allocated for it.
 * Generous (OMPL.app's Apartment, the largest shared scene, has ~40k triangles), yet small enough
 * that one scene cannot occupy the server's single scene builder for minutes. */
inline constexpr std::size_t kMaxMeshTriangles = 2'000'000;
inline constexpr std::size_t kMaxMeshVertices = 6'000'000;
inline constexpr std::size_t kMaxRobotParts = 64;
inline constexpr std::size_t kMaxBitmapSide = 8192;
inline constexpr std::size_t kMaxPathStates = 1'000'000;
inline constexpr std::size_t kMaxFleetPeers = 4096;

/** Per message type M: the C type, its descriptor, fromWire (throws std::invalid_argument naming the
 * problem when the sample is structurally malformed), keyOf (never throws: only the key fields, so
 * that a malformed request can still be answered) and an OwnedWire that lays out a message as a C
 * struct whose buffers point into the message and into the OwnedWire: it must outlive neither. */
template <class M>
struct Traits;

template <>
struct Traits<msg::Scene> {
  using Wire = rmpd_wire_Scene;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_Scene_desc; }
  static msg::Scene fromWire(const Wire& wire);
  static msg::Scene keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::Scene& scene);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    struct FlatMesh {
      std::vector<double> vertices;
      std::vector<std::uint32_t> indices;
    };
    FlatMesh environment_;
    std::vector<FlatMesh> robot_;
    std::vector<rmpd_wire_Mesh> robotWire_;
    std::vector<double> goalPose_;      // the default query's goal pose, x y z qx qy qz qw
    std::vector<double> approachAxis_;
    std::vector<double> start_;
    std::vector<double> goal_;
    Wire wire_{};
  };
};

template <>
struct Traits<msg::PlanRequest> {
  using Wire = rmpd_wire_PlanRequest;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_PlanRequest_desc; }
  static msg::PlanRequest fromWire(const Wire& wire);
  static msg::PlanRequest keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::PlanRequest& request);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    std::vector<double> goalPose_;  // x y z qx qy qz qw
    std::vector<double> approachAxis_;
    Wire wire_{};
  };
};

template <>
struct Traits<msg::PlanResult> {
  using Wire = rmpd_wire_PlanResult;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_PlanResult_desc; }
  static msg::PlanResult fromWire(const Wire& wire);
  static msg::PlanResult keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::PlanResult& result);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    std::vector<rmpd_wire_State> path_;
    Wire wire_{};
  };
};

template <>
struct Traits<msg::PlanFeedback> {
  using Wire = rmpd_wire_PlanFeedback;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_PlanFeedback_desc; }
  static msg::PlanFeedback fromWire(const Wire& wire);
  static msg::PlanFeedback keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::PlanFeedback& feedback);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    std::vector<rmpd_wire_State> path_;
    Wire wire_{};
  };
};

template <>
struct Traits<msg::Cancel> {
  using Wire = rmpd_wire_Cancel;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_Cancel_desc; }
  static msg::Cancel fromWire(const Wire& wire);
  static msg::Cancel keyOf(const Wire& wire) { return fromWire(wire); }
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::Cancel& cancel);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    Wire wire_{};
  };
};

template <>
struct Traits<msg::Claim> {
  using Wire = rmpd_wire_Claim;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_Claim_desc; }
  static msg::Claim fromWire(const Wire& wire);
  static msg::Claim keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::Claim& claim);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    Wire wire_{};
  };
};

template <>
struct Traits<msg::ServerStatus> {
  using Wire = rmpd_wire_ServerStatus;
  static const dds_topic_descriptor_t* descriptor() { return &rmpd_wire_ServerStatus_desc; }
  static msg::ServerStatus fromWire(const Wire& wire);
  static msg::ServerStatus keyOf(const Wire& wire);
  class OwnedWire {
   public:
    explicit OwnedWire(const msg::ServerStatus& status);
    OwnedWire(const OwnedWire&) = delete;
    OwnedWire& operator=(const OwnedWire&) = delete;
    const Wire* get() const { return &wire_; }

   private:
    std::vector<rmpd_wire_SceneInfo> scenes_;
    std::vector<rmpd_wire_SceneRejection> rejections_;
    std::vector<char*> peers_;
    Wire wire_{};
  };
};

}  // namespace rmpd::wire
