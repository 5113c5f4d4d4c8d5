#include "monitor/topic_csv.h"

#include <stdexcept>

namespace rovsim {

namespace {

// Header fields first; %.17g keeps every double exactly.
void header_fields(std::FILE* f, std::uint64_t seq, double sim_time, std::int64_t wall_ns) {
  std::fprintf(f, "%llu,%.17g,%lld", static_cast<unsigned long long>(seq), sim_time,
               static_cast<long long>(wall_ns));
}

template <std::size_t N>
void fields(std::FILE* f, const std::array<double, N>& values) {
  for (double v : values) std::fprintf(f, ",%.17g", v);
}

template <std::size_t N>
void flags(std::FILE* f, const std::array<bool, N>& values) {
  for (bool v : values) std::fprintf(f, ",%d", v ? 1 : 0);
}

}  // namespace

TopicCsv::~TopicCsv() {
  if (file_ != nullptr) std::fclose(file_);
}

void TopicCsv::open(const std::string& dir, const std::string& name, const char* header) {
  const std::string path = dir + "/" + name + ".csv";
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write " + path);
  std::fprintf(file_, "%s\n", header);
}

const char* TopicCsv::header_state() {
  return "seq,sim_time,source_time_ns,x,y,z,phi,theta,psi,u,v,w,p,q,r,"
         "u_dot,v_dot,w_dot,p_dot,q_dot,r_dot,f1,f2,f3,f4,f5,f6,f7,f8,running";
}
const char* TopicCsv::header_wrench() {
  return "seq,sim_time,source_time_ns,X,Y,Z,K,M,N,state_seq";
}
const char* TopicCsv::header_thrust() {
  return "seq,sim_time,source_time_ns,f1,f2,f3,f4,f5,f6,f7,f8,"
         "req_X,req_Y,req_Z,req_K,req_M,req_N,ach_X,ach_Y,ach_Z,ach_K,ach_M,ach_N,scale,"
         "sat1,sat2,sat3,sat4,sat5,sat6,sat7,sat8,wrench_seq";
}
const char* TopicCsv::header_disturbance() {
  return "seq,sim_time,source_time_ns,current_n,current_e,current_d,current_speed,"
         "current_direction_deg,X,Y,Z,K,M,N,preset,amplitude";
}
const char* TopicCsv::header_status() {
  return "seq,sim_time,source_time_ns,law,reference,"
         "xd,yd,zd,phid,thetad,psid,xd_dot,yd_dot,zd_dot,phid_dot,thetad_dot,psid_dot,"
         "xd_ddot,yd_ddot,zd_ddot,phid_ddot,thetad_ddot,psid_ddot,"
         "ex,ey,ez,ephi,etheta,epsi,sx,sy,sz,sphi,stheta,spsi,"
         "dhat_x,dhat_y,dhat_z,dhat_phi,dhat_theta,dhat_psi,k1_x,k1_y,k1_z,k1_phi,k1_theta,k1_psi,"
         "adaptation_frozen";
}

void TopicCsv::write(const msg::VehicleState& s) {
  header_fields(file_, s.seq(), s.sim_time(), s.source_time_ns());
  fields(file_, s.eta());
  fields(file_, s.nu());
  fields(file_, s.nu_dot());
  fields(file_, s.thrust());
  std::fprintf(file_, ",%d\n", s.running() ? 1 : 0);
}

void TopicCsv::write(const msg::WrenchCommand& s) {
  header_fields(file_, s.seq(), s.sim_time(), s.source_time_ns());
  fields(file_, s.tau());
  std::fprintf(file_, ",%llu\n", static_cast<unsigned long long>(s.state_seq()));
}

void TopicCsv::write(const msg::ThrusterCommand& s) {
  header_fields(file_, s.seq(), s.sim_time(), s.source_time_ns());
  fields(file_, s.thrust());
  fields(file_, s.requested_wrench());
  fields(file_, s.achieved_wrench());
  std::fprintf(file_, ",%.17g", s.scale());
  flags(file_, s.saturated());
  std::fprintf(file_, ",%llu\n", static_cast<unsigned long long>(s.wrench_seq()));
}

void TopicCsv::write(const msg::Disturbance& s) {
  header_fields(file_, s.seq(), s.sim_time(), s.source_time_ns());
  fields(file_, s.current_ned());
  std::fprintf(file_, ",%.17g,%.17g", s.current_speed(), s.current_direction_deg());
  fields(file_, s.wrench_body());
  std::fprintf(file_, ",%d,%.17g\n", static_cast<int>(s.preset()), s.amplitude());
}

void TopicCsv::write(const msg::ControllerStatus& s) {
  header_fields(file_, s.seq(), s.sim_time(), s.source_time_ns());
  std::fprintf(file_, ",%s,%s", s.law() == msg::LAW_ASM ? "asm" : "smc",
               s.reference() == msg::REFERENCE_SPIRAL ? "spiral" : "hold");
  fields(file_, s.eta_d());
  fields(file_, s.eta_d_dot());
  fields(file_, s.eta_d_ddot());
  fields(file_, s.error());
  fields(file_, s.surface());
  fields(file_, s.d_hat());
  fields(file_, s.k1());
  std::fprintf(file_, ",%d\n", s.adaptation_frozen() ? 1 : 0);
}

}  // namespace rovsim
