// rtnetlink and interface ioctls for the VM tests (vcan_link.hpp).
#include "tests/vm/vcan_link.hpp"

#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "tests/vm/unique_fd.hpp"

namespace handgrid::vm {
namespace {

struct LinkRequest {
  nlmsghdr header;
  ifinfomsg info;
  char attributes[256];
};

rtattr* append_attribute(LinkRequest& request, unsigned short type, const void* data,
                         std::size_t size) {
  auto* attribute = reinterpret_cast<rtattr*>(reinterpret_cast<char*>(&request) +
                                              NLMSG_ALIGN(request.header.nlmsg_len));
  attribute->rta_type = type;
  attribute->rta_len = static_cast<unsigned short>(RTA_LENGTH(size));
  if (size > 0) std::memcpy(RTA_DATA(attribute), data, size);
  request.header.nlmsg_len = NLMSG_ALIGN(request.header.nlmsg_len) + RTA_ALIGN(attribute->rta_len);
  return attribute;
}

// Sends one request and waits for the kernel's acknowledgement.
bool talk(LinkRequest& request) {
  UniqueFd s(::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE));
  if (!s.valid()) return false;
  if (::send(s.get(), &request, request.header.nlmsg_len, 0) < 0) return false;
  if (!wait_readable(s.get(), 5000)) {
    errno = ETIMEDOUT;
    return false;
  }
  char reply[1024];
  const ssize_t n = ::recv(s.get(), reply, sizeof reply, 0);
  if (n < static_cast<ssize_t>(NLMSG_LENGTH(sizeof(nlmsgerr)))) return false;
  const auto* header = reinterpret_cast<const nlmsghdr*>(reply);
  if (header->nlmsg_type != NLMSG_ERROR) return false;
  const auto* error = reinterpret_cast<const nlmsgerr*>(NLMSG_DATA(header));
  errno = -error->error;
  return error->error == 0;
}

LinkRequest link_request(unsigned short type, unsigned short flags) {
  LinkRequest request{};
  request.header.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  request.header.nlmsg_type = type;
  request.header.nlmsg_flags = static_cast<unsigned short>(NLM_F_REQUEST | NLM_F_ACK | flags);
  request.info.ifi_family = AF_UNSPEC;
  return request;
}

bool interface_ioctl(const std::string& name, unsigned long request, ifreq& ifr) {
  UniqueFd s(::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE));
  if (!s.valid()) return false;
  std::strncpy(ifr.ifr_name, name.c_str(), IFNAMSIZ - 1);
  return ::ioctl(s.get(), request, &ifr) == 0;
}

}  // namespace

bool add_vcan(const std::string& name) {
  LinkRequest request = link_request(RTM_NEWLINK, NLM_F_CREATE | NLM_F_EXCL);
  append_attribute(request, IFLA_IFNAME, name.c_str(), name.size() + 1);
  rtattr* link_info = append_attribute(request, IFLA_LINKINFO, nullptr, 0);
  append_attribute(request, IFLA_INFO_KIND, "vcan", 4);
  link_info->rta_len =
      static_cast<unsigned short>(reinterpret_cast<char*>(&request) + request.header.nlmsg_len -
                                  reinterpret_cast<char*>(link_info));
  return talk(request);
}

bool delete_link(const std::string& name) {
  LinkRequest request = link_request(RTM_DELLINK, 0);
  append_attribute(request, IFLA_IFNAME, name.c_str(), name.size() + 1);
  return talk(request);
}

bool set_link_up(const std::string& name, bool up) {
  ifreq ifr{};
  if (!interface_ioctl(name, SIOCGIFFLAGS, ifr)) return false;
  ifr.ifr_flags = static_cast<short>(up ? (ifr.ifr_flags | IFF_UP) : (ifr.ifr_flags & ~IFF_UP));
  return interface_ioctl(name, SIOCSIFFLAGS, ifr);
}

bool set_mtu(const std::string& name, int mtu) {
  ifreq ifr{};
  ifr.ifr_mtu = mtu;
  return interface_ioctl(name, SIOCSIFMTU, ifr);
}

}  // namespace handgrid::vm
