"""The local ENU frame at a WGS 84 origin, by pyproj (PROJ's `cart` and `topocentric` steps):
shared by scripts/check-geojson.py and scripts/check-qgc.py."""
import pyproj


def topocentric(origin):
    """A function (lon_deg, lat_deg, height_m) -> (east, north, up) in metres from `origin`,
    a (lat_deg, lon_deg, height_m) triple."""
    lat0, lon0, h0 = origin
    pipe = (f"+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
            f"+step +proj=cart +ellps=WGS84 "
            f"+step +proj=topocentric +ellps=WGS84 +lat_0={lat0} +lon_0={lon0} +h_0={h0}")
    t = pyproj.Transformer.from_pipeline(pipe)
    return lambda lon, lat, h: t.transform(lon, lat, h)


def geodetic(origin):
    """The inverse of `topocentric`: a function (east, north, up) -> (lon_deg, lat_deg, height_m)."""
    lat0, lon0, h0 = origin
    pipe = (f"+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
            f"+step +proj=cart +ellps=WGS84 "
            f"+step +proj=topocentric +ellps=WGS84 +lat_0={lat0} +lon_0={lon0} +h_0={h0}")
    t = pyproj.Transformer.from_pipeline(pipe)
    return lambda e, n, u: t.transform(e, n, u, direction="INVERSE")
