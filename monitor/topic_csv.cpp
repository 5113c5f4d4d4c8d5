#include "monitor/topic_csv.h"

#include <charconv>
#include <stdexcept>

namespace rovsim {

namespace {

// Rows are built in a buffer with std::to_chars (shortest text that reads back to the same
// double), which is several times faster than printf("%.17g") at lockstep rates. A full row of
// the longest tether (501 nodes, 3 doubles of at most 24 characters each) needs kTetherRowBytes.
constexpr std::size_t kRowBytes = 4096;
constexpr std::size_t kTetherRowBytes = 40960;
template <std::size_t Bytes = kRowBytes>
class Row {
 public:
  void number(double v) { put(v); }
  void integer(long long v) { put(v); }
  void text(const char* s) {
    sep();
    while (*s != '\0' && size_ < sizeof(buffer_) - 2) buffer_[size_++] = *s++;
  }
  // Fixed arrays and the per-thruster sequences alike.
  template <typename Values>
  void numbers(const Values& values) {
    for (double v : values) put(v);
  }
  template <typename Values>
  void flags(const Values& values) {
    for (bool v : values) put(v ? 1LL : 0LL);
  }
  void clear() { size_ = 0; }
  // Unlocked: a TopicCsv is written by one thread at a time (its recorder's, under the
  // record's lock). The stream's own lock and unlock, two atomic exchanges a row, were 3 % of a
  // composed fleet's CPU (perf, issue 32).
  void write_to(std::FILE* file) {
    buffer_[size_++] = '\n';
    fwrite_unlocked(buffer_, 1, size_, file);
  }

 private:
  void sep() {
    if (size_ > 0) buffer_[size_++] = ',';
  }
  template <typename T>
  void put(T v) {
    sep();
    const auto result = std::to_chars(buffer_ + size_, buffer_ + sizeof(buffer_) - 2, v);
    size_ = static_cast<std::size_t>(result.ptr - buffer_);
  }
  char buffer_[Bytes];
  std::size_t size_ = 0;
};

template <typename RowType>
void header_fields(RowType& row, std::uint64_t seq, double sim_time, std::int64_t wall_ns) {
  row.integer(static_cast<long long>(seq));
  row.number(sim_time);
  row.integer(static_cast<long long>(wall_ns));
}

// "prefix1,prefix2,…,prefixN," for N thrusters.
std::string numbered(const char* prefix, int count) {
  std::string out;
  for (int i = 1; i <= count; ++i) out += prefix + std::to_string(i) + ",";
  return out;
}

}  // namespace

TopicCsv::~TopicCsv() {
  if (file_ != nullptr) std::fclose(file_);
}

void TopicCsv::open(const std::string& dir, const std::string& name, const std::string& header) {
  const std::string path = dir + "/" + name + ".csv";
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write " + path);
  // glibc ignores the size asked for without a buffer (it then writes in 4 KiB pieces: a
  // vehicle's record was about 100 write() calls a second), so the buffer is given.
  buffer_ = std::make_unique<char[]>(kBufferBytes);
  std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes);
  std::fprintf(file_, "%s\n", header.c_str());
}

std::string TopicCsv::header_state(int thrusters) {
  return "seq,sim_time,source_time_ns,x,y,z,phi,theta,psi,u,v,w,p,q,r,"
         "u_dot,v_dot,w_dot,p_dot,q_dot,r_dot," +
         numbered("f", thrusters) + "command_scale,running,thrust_state_seq,thrust_on_time";
}
std::string TopicCsv::header_wrench() {
  return "seq,sim_time,source_time_ns,valid_until,X,Y,Z,K,M,N,state_seq";
}
std::string TopicCsv::header_thrust(int thrusters) {
  return "seq,sim_time,source_time_ns,valid_until," + numbered("f", thrusters) +
         "req_X,req_Y,req_Z,req_K,req_M,req_N,ach_X,ach_Y,ach_Z,ach_K,ach_M,ach_N,scale," +
         numbered("sat", thrusters) + "wrench_seq,state_seq";
}
std::string TopicCsv::header_disturbance() {
  return "seq,sim_time,source_time_ns,valid_until,current_n,current_e,current_d,current_speed,"
         "current_direction_deg,X,Y,Z,K,M,N,preset,amplitude";
}
std::string TopicCsv::header_status() {
  return "seq,sim_time,source_time_ns,law,reference,"
         "xd,yd,zd,phid,thetad,psid,xd_dot,yd_dot,zd_dot,phid_dot,thetad_dot,psid_dot,"
         "xd_ddot,yd_ddot,zd_ddot,phid_ddot,thetad_ddot,psid_ddot,"
         "ex,ey,ez,ephi,etheta,epsi,sx,sy,sz,sphi,stheta,spsi,"
         "dhat_x,dhat_y,dhat_z,dhat_phi,dhat_theta,dhat_psi,k1_x,k1_y,k1_z,k1_phi,k1_theta,k1_psi,"
         "adaptation_frozen";
}

std::string TopicCsv::header_dvl() {
  return "seq,sim_time,source_time_ns,measurement_time,valid,u,v,w,altitude,"
         "beam1_range,beam2_range,beam3_range,beam4_range,beam1_valid,beam2_valid,beam3_valid,"
         "beam4_valid,valid_beams";
}
std::string TopicCsv::header_depth() {
  return "seq,sim_time,source_time_ns,measurement_time,valid,depth";
}
std::string TopicCsv::header_ahrs() {
  return "seq,sim_time,source_time_ns,measurement_time,valid,phi,theta,psi,p,q,r";
}
std::string TopicCsv::header_usbl() {
  return "seq,sim_time,source_time_ns,measurement_time,valid,x,y,z,slant_range,sigma";
}
std::string TopicCsv::header_nav_state() {
  return "seq,sim_time,source_time_ns,state_seq,x,y,z,phi,theta,psi,u,v,w,p,q,r,"
         "bias_p,bias_q,bias_r,sigma_x,sigma_y,sigma_z,sigma_phi,sigma_theta,sigma_psi,"
         "sigma_u,sigma_v,sigma_w,sigma_p,sigma_q,sigma_r,last_fused_time,fused,late,too_late,"
         "invalid,running,initialized,altitude,altitude_valid";
}

std::string TopicCsv::header_altimeter() {
  return "seq,sim_time,source_time_ns,measurement_time,valid,range,confidence";
}
std::string TopicCsv::header_tether(int nodes) {
  std::string out =
      "seq,sim_time,source_time_ns,state_seq,segments,length,top_tension,vehicle_tension,"
      "max_tension,breaking_strength,over_breaking_strength,fx,fy,fz";
  for (int i = 0; i < nodes; ++i) {
    const std::string n = std::to_string(i);
    out += ",x" + n + ",y" + n + ",z" + n;
  }
  return out;
}
std::string TopicCsv::header_seabed_contact() {
  return "seq,sim_time,source_time_ns,state_seq,on_bottom,points_in_contact,normal_force,"
         "fx,fy,fz,wx,wy,wz,wk,wm,wn,max_penetration,lowest_clearance,seabed_depth,altitude";
}

namespace {
template <typename Sample>
void sensor_fields(Row<>& row, const Sample& s) {
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.number(s.measurement_time());
  row.integer(s.valid() ? 1 : 0);
}
}  // namespace

void TopicCsv::write(const msg::DvlSample& s) {
  Row<> row;
  sensor_fields(row, s);
  row.numbers(s.velocity_body());
  row.number(s.altitude_m());
  row.numbers(s.beam_range_m());
  for (bool valid : s.beam_valid()) row.integer(valid ? 1 : 0);
  row.integer(static_cast<long long>(s.valid_beams()));
  row.write_to(file_);
}

void TopicCsv::write(const msg::DepthSample& s) {
  Row<> row;
  sensor_fields(row, s);
  row.number(s.depth_m());
  row.write_to(file_);
}

void TopicCsv::write(const msg::AhrsSample& s) {
  Row<> row;
  sensor_fields(row, s);
  row.numbers(s.euler());
  row.numbers(s.angular_rate());
  row.write_to(file_);
}

void TopicCsv::write(const msg::UsblSample& s) {
  Row<> row;
  sensor_fields(row, s);
  row.numbers(s.position_ned());
  row.number(s.slant_range_m());
  row.number(s.sigma_m());
  row.write_to(file_);
}

void TopicCsv::write(const msg::NavState& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.integer(static_cast<long long>(s.state_seq()));
  row.numbers(s.eta());
  row.numbers(s.nu());
  row.numbers(s.gyro_bias());
  row.numbers(s.sigma());
  row.number(s.last_fused_time());
  row.integer(static_cast<long long>(s.fused()));
  row.integer(static_cast<long long>(s.late()));
  row.integer(static_cast<long long>(s.too_late()));
  row.integer(static_cast<long long>(s.invalid()));
  row.integer(s.running() ? 1 : 0);
  row.integer(s.initialized() ? 1 : 0);
  row.number(s.altitude_m());
  row.integer(s.altitude_valid() ? 1 : 0);
  row.write_to(file_);
}

void TopicCsv::write(const msg::VehicleState& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.numbers(s.eta());
  row.numbers(s.nu());
  row.numbers(s.nu_dot());
  row.numbers(s.thrust());
  row.number(s.command_scale());
  row.integer(s.running() ? 1 : 0);
  row.integer(static_cast<long long>(s.thrust_state_seq()));
  row.integer(s.thrust_on_time() ? 1 : 0);
  row.write_to(file_);
}

void TopicCsv::write(const msg::WrenchCommand& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.number(s.valid_until());
  row.numbers(s.tau());
  row.integer(static_cast<long long>(s.state_seq()));
  row.write_to(file_);
}

void TopicCsv::write(const msg::ThrusterCommand& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.number(s.valid_until());
  row.numbers(s.thrust());
  row.numbers(s.requested_wrench());
  row.numbers(s.achieved_wrench());
  row.number(s.scale());
  row.flags(s.saturated());
  row.integer(static_cast<long long>(s.wrench_seq()));
  row.integer(static_cast<long long>(s.state_seq()));
  row.write_to(file_);
}

void TopicCsv::write(const msg::Disturbance& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.number(s.valid_until());
  row.numbers(s.current_ned());
  row.number(s.current_speed());
  row.number(s.current_direction_deg());
  row.numbers(s.wrench_body());
  row.integer(static_cast<int>(s.preset()));
  row.number(s.amplitude());
  row.write_to(file_);
}

void TopicCsv::write(const msg::ControllerStatus& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.text(law_name(s.law()));
  row.text(reference_name(s.reference()));
  row.numbers(s.eta_d());
  row.numbers(s.eta_d_dot());
  row.numbers(s.eta_d_ddot());
  row.numbers(s.error());
  row.numbers(s.surface());
  row.numbers(s.d_hat());
  row.numbers(s.k1());
  row.integer(s.adaptation_frozen() ? 1 : 0);
  row.write_to(file_);
}

void TopicCsv::write(const msg::SeabedContact& s) {
  Row<> row;
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.integer(static_cast<long long>(s.state_seq()));
  row.integer(s.on_bottom() ? 1 : 0);
  row.integer(static_cast<long long>(s.points_in_contact()));
  row.number(s.normal_force_n());
  row.numbers(s.force_ned());
  row.numbers(s.wrench_body());
  row.number(s.max_penetration_m());
  row.number(s.lowest_clearance_m());
  row.number(s.seabed_depth_m());
  row.number(s.altitude_m());
  row.write_to(file_);
}

void TopicCsv::write(const msg::Tether& s) {
  static thread_local Row<kTetherRowBytes> row;  // 40 kB: not on a DDS thread's stack
  row.clear();
  header_fields(row, s.seq(), s.sim_time(), s.source_time_ns());
  row.integer(static_cast<long long>(s.state_seq()));
  row.integer(static_cast<long long>(s.segments()));
  row.number(s.length_m());
  row.number(s.top_tension_n());
  row.number(s.vehicle_tension_n());
  row.number(s.max_tension_n());
  row.number(s.breaking_strength_n());
  row.integer(s.over_breaking_strength() ? 1 : 0);
  row.numbers(s.vehicle_force_ned());
  row.numbers(s.node_position_ned());
  row.write_to(file_);
}

void TopicCsv::write(const msg::AltimeterSample& s) {
  Row<> row;
  sensor_fields(row, s);
  row.number(s.range_m());
  row.number(s.confidence_pct());
  row.write_to(file_);
}

}  // namespace rovsim
