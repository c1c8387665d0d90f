#pragma once

// Shared by IgtlLink.cpp (sending) and IgtlStreamParser.cpp (receiving); not
// a public header: it includes OpenIGTLink's.
#include <igtlMessageBase.h>
#include <igtlMessageHeader.h>
#include <igtl_header.h>
#include <igtl_ndarray.h>

#include <Eigen/Core>

#include <cstring>
#include <mutex>

namespace mrnav::link::detail {

// The igtl ObjectFactory initialises its factory list lazily and without a
// lock; do it once before any thread creates messages.
inline void initialiseIgtl()
{
  static std::once_flag once;
  std::call_once(once, [] { igtl::MessageHeader::Pointer h = igtl::MessageHeader::New(); });
}

// NDARRAY of 3 float64, dim 1, size [3], packed by the igtl_ndarray C API.
class Vector3NDArrayMessage : public igtl::MessageBase
{
public:
  typedef Vector3NDArrayMessage Self;
  typedef igtl::MessageBase Superclass;
  typedef igtl::SmartPointer<Self> Pointer;
  typedef igtl::SmartPointer<const Self> ConstPointer;
  igtlTypeMacro(Vector3NDArrayMessage, igtl::MessageBase);
  igtlNewMacro(Vector3NDArrayMessage);

  void setValues(const Eigen::Vector3d& v) { values_ = v; }
  const Eigen::Vector3d& values() const { return values_; }

protected:
  Vector3NDArrayMessage() { m_DefaultBodyType = "NDARRAY"; }
  ~Vector3NDArrayMessage() override = default;

  int GetBodyPackSize() override { return 2 + 2 + 3 * 8; }
  int PackBody() override
  {
    AllocatePack();
    igtl_ndarray_info info;
    igtl_ndarray_init_info(&info);
    info.type = IGTL_NDARRAY_STYPE_TYPE_FLOAT64;
    info.dim = 1;
    igtl_uint16 size = 3;
    if (!igtl_ndarray_alloc_info(&info, &size))
      return 0;
    std::memcpy(info.array, values_.data(), 3 * sizeof(double));
    int ok = igtl_ndarray_pack(&info, m_Body, IGTL_TYPE_PREFIX_NONE);
    igtl_ndarray_free_info(&info);
    return ok ? 1 : 0;
  }
  // The body was validated (type float64, 3 elements, exact size) before.
  int UnpackBody() override
  {
    igtl_ndarray_info info;
    igtl_ndarray_init_info(&info);
    int ok = igtl_ndarray_unpack(IGTL_TYPE_PREFIX_NONE, m_Body, &info, GetPackBodySize());
    if (ok && info.type == IGTL_NDARRAY_STYPE_TYPE_FLOAT64 && info.array)
      std::memcpy(values_.data(), info.array, 3 * sizeof(double));
    igtl_ndarray_free_info(&info);
    return ok;
  }

private:
  Eigen::Vector3d values_ = Eigen::Vector3d::Zero();
};

} // namespace mrnav::link::detail
