// The OpenCV peer of gl.dewarp (see dewarp_opencv.h): thin wrappers, no logic of their own.
#include "dewarp_opencv.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <vector>

static cv::Matx33d camera(const double K[4])
{
    return cv::Matx33d(K[0], 0, K[2], 0, K[1], K[3], 0, 0, 1);
}

template <class F> static int guarded(F f)
{
    try {
        cv::setNumThreads(0); // deterministic and no worker threads left behind
        f();
        return 0;
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "opencv: %s\n", e.what());
        return -1;
    }
}

extern "C" int cv_undistort(uint8_t* dst, const uint8_t* src, int width, int height,
                            const double K[4], const double D[8])
{
    return guarded([&] {
        cv::Mat s(height, width, CV_8UC1, const_cast<uint8_t*>(src));
        cv::Mat d(height, width, CV_8UC1, dst);
        cv::Mat dist(1, 8, CV_64F, const_cast<double*>(D));
        cv::undistort(s, d, camera(K), dist);
    });
}

extern "C" int cv_fisheye_undistort(uint8_t* dst, const uint8_t* src, int width, int height,
                                    const double K[4], const double D[4], const double Knew[4])
{
    return guarded([&] {
        cv::Mat s(height, width, CV_8UC1, const_cast<uint8_t*>(src));
        cv::Mat d(height, width, CV_8UC1, dst);
        cv::Mat dist(1, 4, CV_64F, const_cast<double*>(D));
        cv::fisheye::undistortImage(s, d, camera(K), dist, camera(Knew));
    });
}

extern "C" int cv_project(double* pixels, const double* xy, size_t count, const double K[4],
                          const double D[8])
{
    return guarded([&] {
        std::vector<cv::Point3d> p(count);
        for (size_t i = 0; i < count; i++)
            p[i] = cv::Point3d(xy[2 * i], xy[2 * i + 1], 1);
        std::vector<cv::Point2d> out;
        cv::Mat dist(1, 8, CV_64F, const_cast<double*>(D));
        cv::projectPoints(p, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera(K), dist, out);
        for (size_t i = 0; i < count; i++)
            pixels[2 * i] = out[i].x, pixels[2 * i + 1] = out[i].y;
    });
}

extern "C" int cv_undistort_points(double* ideal, const double* distorted, size_t count,
                                   const double K[4], const double D[8], int iterations)
{
    return guarded([&] {
        cv::Mat src((int)count, 1, CV_64FC2, const_cast<double*>(distorted));
        cv::Mat dst((int)count, 1, CV_64FC2, ideal);
        cv::Mat dist(1, 8, CV_64F, const_cast<double*>(D));
        cv::undistortPoints(src, dst, camera(K), dist, cv::noArray(), camera(K),
                            cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                             iterations, 1e-14));
    });
}

extern "C" int cv_remap(uint8_t* dst, const uint8_t* src, int width, int height, const double* map)
{
    return guarded([&] {
        cv::Mat s(height, width, CV_8UC1, const_cast<uint8_t*>(src));
        cv::Mat d(height, width, CV_8UC1, dst);
        cv::Mat mx(height, width, CV_32F), my(height, width, CV_32F);
        for (int v = 0; v < height; v++)
            for (int u = 0; u < width; u++) {
                mx.at<float>(v, u) = (float)map[2 * ((size_t)v * width + u)];
                my.at<float>(v, u) = (float)map[2 * ((size_t)v * width + u) + 1];
            }
        cv::remap(s, d, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    });
}
