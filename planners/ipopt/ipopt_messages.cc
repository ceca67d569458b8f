#include "hpomdp/planners/ipopt/ipopt_messages.h"

#include <IpReturnCodes.hpp>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hpomdp {

namespace {

// Requests to and answers from a solver worker as bytes (the same binary on both ends).
class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void Put(const Eigen::VectorXd& v) {
    Put(static_cast<std::int64_t>(v.size()));
    if (v.size() > 0)
      bytes_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * v.size());
  }
  void Put(const std::string& text) {
    Put(static_cast<std::int64_t>(text.size()));
    bytes_ += text;
  }
  std::string bytes() && { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  void Get(T* value) {
    static_assert(std::is_trivially_copyable_v<T>);
    memcpy(value, Take(sizeof *value), sizeof *value);
  }
  void Get(Eigen::VectorXd* v) {
    std::int64_t size = 0;
    Get(&size);
    const char* data = Take(static_cast<std::int64_t>(sizeof(double)) * size);
    v->resize(size);
    if (size > 0) memcpy(v->data(), data, sizeof(double) * size);  // an empty one has no data
  }
  void Get(std::string* text) {
    std::int64_t size = 0;
    Get(&size);
    text->assign(Take(size), size);
  }

 private:
  const char* Take(std::int64_t size) {
    if (size < 0 || static_cast<std::size_t>(size) > bytes_.size() - at_) {
      throw std::runtime_error("DirectPlanner: a message to or from a solver process is truncated");
    }
    const char* p = bytes_.data() + at_;
    at_ += static_cast<std::size_t>(size);
    return p;
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

// Both directions of an encoding in one field list per type, so that they cannot drift apart.
template <typename Visit>
void Fields(const Visit& s, IpoptOutcome* o) {
  BeliefPlanStats& st = o->stats;
  for (auto* count :
       {&o->status, &st.iterations, &st.objective_evaluations, &st.constraint_evaluations,
        &st.gradient_evaluations, &st.jacobian_evaluations, &st.hessian_evaluations}) {
    s(count);
  }
  for (auto* time : {&st.dynamics_time_s, &st.derivatives_time_s, &st.hessian_time_s,
                     &st.child_cpu_time_s, &o->cost}) {
    s(time);
  }
  for (auto* v : {&o->x, &o->duals.constraints, &o->duals.lower, &o->duals.upper}) s(v);
  s(&st.status);
  s(&o->first_error);
}

template <typename Visit>
void Fields(const Visit& s, IpoptRequest* r) {
  for (auto* v :
       {&r->b0, &r->goal, &r->x0, &r->duals.constraints, &r->duals.lower, &r->duals.upper}) {
    s(v);
  }
  s(&r->warm);
}

template <typename T>
std::string Encode(T value) {
  ByteWriter w;
  Fields([&w](auto* field) { w.Put(*field); }, &value);
  return std::move(w).bytes();
}

template <typename T>
T Decode(const std::string& bytes) {
  ByteReader r(bytes);
  T value;
  Fields([&r](auto* field) { r.Get(field); }, &value);
  return value;
}

}  // namespace

bool IpoptOutcome::succeeded() const {
  return status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
}

std::string EncodeIpoptRequest(const IpoptRequest& request) { return Encode(request); }
IpoptRequest DecodeIpoptRequest(const std::string& bytes) { return Decode<IpoptRequest>(bytes); }
std::string EncodeIpoptOutcome(const IpoptOutcome& outcome) { return Encode(outcome); }
IpoptOutcome DecodeIpoptOutcome(const std::string& bytes) { return Decode<IpoptOutcome>(bytes); }

}  // namespace hpomdp
