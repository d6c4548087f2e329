"""Local east-north-up <-> WGS84 conversion about a geographic origin.

The worlds are at most a few hundred metres across, so a local tangent plane with the WGS84 meridian and
prime-vertical radii of curvature at the origin is exact to well under a millimetre per 100 m (the error
grows with the square of the distance over the Earth radius).
"""
import math

WGS84_A = 6378137.0                    # semi-major axis [m]
WGS84_F = 1.0 / 298.257223563          # flattening [-]
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)   # first eccentricity squared [-]


class LocalTangentPlane:
    """ENU metres about (lat0, lon0, alt0) <-> latitude/longitude in degrees, altitude in metres."""

    def __init__(self, latitude_deg, longitude_deg, altitude_m=0.0):
        if not (-90.0 < latitude_deg < 90.0) or not (-180.0 <= longitude_deg <= 180.0):
            raise ValueError("GPS origin (%r, %r) is not a valid latitude/longitude"
                             % (latitude_deg, longitude_deg))
        self.lat0, self.lon0, self.alt0 = float(latitude_deg), float(longitude_deg), float(altitude_m)
        phi = math.radians(self.lat0)
        s = math.sin(phi)
        w = math.sqrt(1.0 - WGS84_E2 * s * s)
        self.r_meridian = WGS84_A * (1.0 - WGS84_E2) / (w ** 3)   # north-south radius of curvature [m]
        self.r_normal = WGS84_A / w                               # east-west radius of curvature [m]
        self._m_per_deg_lat = math.radians(1.0) * (self.r_meridian + self.alt0)
        self._m_per_deg_lon = math.radians(1.0) * (self.r_normal + self.alt0) * math.cos(phi)

    def to_geodetic(self, east_m, north_m, up_m=0.0):
        """(lat_deg, lon_deg, alt_m) of an ENU point."""
        return (self.lat0 + north_m / self._m_per_deg_lat, self.lon0 + east_m / self._m_per_deg_lon,
                self.alt0 + up_m)

    def to_enu(self, latitude_deg, longitude_deg, altitude_m=None):
        """(east_m, north_m, up_m) of a geodetic point."""
        up = 0.0 if altitude_m is None else altitude_m - self.alt0
        return ((longitude_deg - self.lon0) * self._m_per_deg_lon,
                (latitude_deg - self.lat0) * self._m_per_deg_lat, up)
