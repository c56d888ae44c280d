package org.indoorar.tracking.pose;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * How well a pose fit pins the camera down: the predicted 1-sigma error of the camera centre, from
 * the Jacobian of the reprojection at the fitted pose and the corners' measured noise.
 *
 * <p>The pose T_CO (object points, metres, into the camera) is written as the camera centre C in the
 * object frame and a small rotation δθ of the camera frame; the image positions u(C, δθ) are
 * differentiated numerically (central differences of {@link PnP#project}), and under independent
 * corner noise of σ px per coordinate the parameters' covariance is σ² (JᵀJ)⁻¹. The error reported
 * is the square root of the trace of its C block: the RMS length of the camera centre's error
 * (what a distance to the truth measures), metres.
 *
 * <p>The corner noise comes from the fit's own residuals, with a prior (the corners' noise floor)
 * that keeps a one-marker fit, which has only 8 - 6 = 2 degrees of freedom, from reading its noise
 * off two numbers: σ² = (SS + ν₀ σ₀²) / (dof + ν₀) ({@link #cornerSigmaPx}).
 *
 * <p>Pure, thread-safe.
 */
public final class PoseUncertainty {

    /** The corners' noise floor, pixels per coordinate, the prior of {@link #cornerSigmaPx}. */
    public static final double PRIOR_CORNER_SIGMA_PX = 0.05;

    /** The prior's weight, in degrees of freedom. */
    public static final double PRIOR_DOF = 4;

    private PoseUncertainty() {
    }

    /**
     * The corner noise, pixels per coordinate, from the sum of squared reprojection distances of a fit
     * with {@code points} image points and 6 pose parameters, and the prior.
     */
    public static double cornerSigmaPx(double sumSquaredPx, int points) {
        double dof = Math.max(0, 2.0 * points - 6);
        return Math.sqrt((sumSquaredPx + PRIOR_DOF * PRIOR_CORNER_SIGMA_PX * PRIOR_CORNER_SIGMA_PX) / (dof + PRIOR_DOF));
    }

    /**
     * The predicted RMS error of the camera centre, metres, for the pose {@code cameraFromObject} fitted
     * to object points {@code xyz} (metres, x, y, z triples) with corner noise {@code sigmaPx}; infinite
     * when the points do not pin the pose down (a singular normal matrix).
     */
    public static double positionSigmaMetres(Pose cameraFromObject, double[] xyz, CameraIntrinsics k, double sigmaPx) {
        Matrix3d r = PnP.rotation(cameraFromObject);
        Vec3 t = cameraFromObject.position();
        // camera centre in the object frame: C = -R^T t
        Matrix3d rt = new Matrix3d(r).transpose();
        org.joml.Vector3d c = rt.transform(new org.joml.Vector3d(t.x(), t.y(), t.z())).negate();
        int m = xyz.length / 3 * 2;
        double[][] jac = new double[6][];
        double hc = 1e-6 * Math.max(1, c.length());
        double ha = 1e-6;
        for (int p = 0; p < 6; p++) {
            double h = p < 3 ? hc : ha;
            double[] plus = project(r, c, p, h, xyz, k);
            double[] minus = project(r, c, p, -h, xyz, k);
            double[] col = new double[m];
            for (int i = 0; i < m; i++) {
                col[i] = (plus[i] - minus[i]) / (2 * h);
                if (!Double.isFinite(col[i])) {
                    return Double.POSITIVE_INFINITY;
                }
            }
            jac[p] = col;
        }
        double[][] n = new double[6][6];
        for (int a = 0; a < 6; a++) {
            for (int b = a; b < 6; b++) {
                double s = 0;
                for (int i = 0; i < m; i++) {
                    s += jac[a][i] * jac[b][i];
                }
                n[a][b] = s;
                n[b][a] = s;
            }
        }
        double[][] inv = invert(n);
        if (inv == null) {
            return Double.POSITIVE_INFINITY;
        }
        double trace = inv[0][0] + inv[1][1] + inv[2][2];
        return trace > 0 ? sigmaPx * Math.sqrt(trace) : Double.POSITIVE_INFINITY;
    }

    /**
     * A lone marker's error with its IPPE ambiguity: the linearized error {@code sigmaMetres} describes
     * the chosen solution's valley only, while the other solution, if it reprojects nearly as well, is
     * a second explanation of the same corners. With p its probability under Gaussian corner noise of
     * {@code sigmaPx} (from the difference of the two solutions' squared reprojection errors over the
     * four corners), the error is sqrt(sigma^2 + p |C1 - C2|^2), C the camera centres of the two
     * solutions in the marker frame, metres.
     */
    public static double withAmbiguity(double sigmaMetres, MarkerPose pose, double sigmaPx) {
        if (pose.alternative() == null || !Double.isFinite(pose.alternativeErrorPx())) {
            return sigmaMetres;
        }
        double dss = 4 * (pose.alternativeErrorPx() * pose.alternativeErrorPx()
                - pose.reprojectionErrorPx() * pose.reprojectionErrorPx());
        double z = dss / (2 * sigmaPx * sigmaPx);
        double p = z > 50 ? 0 : 1 / (1 + Math.exp(z));
        org.joml.Vector3d c1 = pose.cameraFromMarker().toMatrix().invert().getTranslation(new org.joml.Vector3d());
        org.joml.Vector3d c2 = pose.alternative().toMatrix().invert().getTranslation(new org.joml.Vector3d());
        double d = c1.distance(c2);
        return Math.sqrt(sigmaMetres * sigmaMetres + p * d * d);
    }

    /** The image points with parameter {@code p} (C x, y, z; then rotation about camera x, y, z) moved by {@code h}. */
    private static double[] project(Matrix3d r, org.joml.Vector3d c, int p, double h, double[] xyz, CameraIntrinsics k) {
        Matrix3d rr = new Matrix3d(r);
        org.joml.Vector3d cc = new org.joml.Vector3d(c);
        if (p < 3) {
            cc.setComponent(p, cc.get(p) + h);
        } else {
            Matrix3d d = new Matrix3d().rotation(h, p == 3 ? 1 : 0, p == 4 ? 1 : 0, p == 5 ? 1 : 0);
            rr = d.mul(rr);
        }
        org.joml.Vector3d tt = rr.transform(new org.joml.Vector3d(cc)).negate();
        Quaterniond q = new Quaterniond().setFromNormalized(rr);
        Pose pose = new Pose(new Vec3(tt.x, tt.y, tt.z), Quat.of(q));
        return PnP.project(pose, xyz, k);
    }

    /** Gauss-Jordan inverse of a symmetric positive definite matrix with scaling; null when singular. */
    static double[][] invert(double[][] a) {
        int n = a.length;
        double[] s = new double[n];
        for (int i = 0; i < n; i++) {
            s[i] = a[i][i] > 0 ? 1 / Math.sqrt(a[i][i]) : 0;
            if (s[i] == 0) {
                return null;
            }
        }
        double[][] m = new double[n][2 * n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                m[i][j] = a[i][j] * s[i] * s[j];
            }
            m[i][n + i] = 1;
        }
        for (int col = 0; col < n; col++) {
            int piv = col;
            for (int i = col + 1; i < n; i++) {
                if (Math.abs(m[i][col]) > Math.abs(m[piv][col])) {
                    piv = i;
                }
            }
            if (Math.abs(m[piv][col]) < 1e-12) {
                return null;
            }
            double[] tmp = m[col];
            m[col] = m[piv];
            m[piv] = tmp;
            double d = m[col][col];
            for (int j = 0; j < 2 * n; j++) {
                m[col][j] /= d;
            }
            for (int i = 0; i < n; i++) {
                if (i != col && m[i][col] != 0) {
                    double f = m[i][col];
                    for (int j = 0; j < 2 * n; j++) {
                        m[i][j] -= f * m[col][j];
                    }
                }
            }
        }
        double[][] out = new double[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                out[i][j] = m[i][n + j] * s[i] * s[j];
            }
        }
        return out;
    }
}
