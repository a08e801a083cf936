#ifndef MPTEB_FRAMEWORK_VERSION_H_
#define MPTEB_FRAMEWORK_VERSION_H_

namespace mpteb {

inline constexpr const char kVersion[] = "0.1.0";

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_VERSION_H_
