/* The OpenCV peer of gl.dewarp (tests/gl/dewarp_opencv.cpp): C entry points into OpenCV's
 * calib3d, so the C test can compare advgl's lens models and warps with OpenCV's own. */
#ifndef ADVGL_TEST_DEWARP_OPENCV_H
#define ADVGL_TEST_DEWARP_OPENCV_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* K: fx, fy, cx, cy. D: OpenCV's order k1, k2, p1, p2, k3, k4, k5, k6 (pinhole) or k1..k4
 * (fisheye). Images: one channel, 8 bits, rows top first, tightly packed. Each returns 0 on
 * success, -1 when OpenCV threw (the message is printed). */

/* cv::undistort(src, dst, K, D): the new camera matrix is K. */
int cv_undistort(uint8_t* dst, const uint8_t* src, int width, int height, const double K[4],
                 const double D[8]);
/* cv::fisheye::undistortImage(src, dst, K, D, Knew) */
int cv_fisheye_undistort(uint8_t* dst, const uint8_t* src, int width, int height,
                         const double K[4], const double D[4], const double Knew[4]);
/* cv::projectPoints of the rays (x, y, 1) (no rotation or translation): pixels. */
int cv_project(double* pixels, const double* xy, size_t count, const double K[4],
               const double D[8]);
/* cv::undistortPoints(distorted, ideal, K, D, noArray(), K) with `iterations` fixed-point
 * steps (TermCriteria COUNT | EPS, epsilon 1e-14). */
int cv_undistort_points(double* ideal, const double* distorted, size_t count, const double K[4],
                        const double D[8], int iterations);

/* cv::remap(src, dst, map_x, map_y, INTER_LINEAR, BORDER_CONSTANT 0): dst(u, v) = src at
 * (map[2 (v w + u)], map[2 (v w + u) + 1]); both images width x height. */
int cv_remap(uint8_t* dst, const uint8_t* src, int width, int height, const double* map);

#ifdef __cplusplus
}
#endif
#endif
