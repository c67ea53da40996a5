// cli.envelope: the GeoJSON envelope and tracks, end to end.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "run.hpp"

using offtrack::test::python;
using offtrack::test::run;
using offtrack::test::shell_quote;
using offtrack::test::slurp;
using offtrack::test::source_file;
using offtrack::test::table1;
using offtrack::test::TempDir;
using offtrack::test::turn90;

namespace {}  // namespace

TEST_CASE("cli.envelope.sayers_geojson_parses_with_envelope_and_tracks") {
  TempDir tmp;
  const auto out = tmp.path("env.geojson");
  const auto r = run(tmp, {"envelope", "--vehicle", table1, "--path", turn90, "-o", out});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  CHECK(tmp.entries() == 1);
  // RFC 7946: closed rings, outer counter-clockwise, holes clockwise; one LineString per track.
  const char* check = R"PY(
import json, sys
d = json.load(open(sys.argv[1]))
assert d['type'] == 'FeatureCollection' and d['units'] == 'ft'
f = d['features']
env = f[0]
assert env['properties']['kind'] == 'envelope' and env['properties']['area'] > 0
g = env['geometry']
polys = [g['coordinates']] if g['type'] == 'Polygon' else g['coordinates']
def area(r):
    return sum(r[k][0] * r[k + 1][1] - r[k + 1][0] * r[k][1] for k in range(len(r) - 1)) / 2
for p in polys:
    for i, ring in enumerate(p):
        assert ring[0] == ring[-1] and len(ring) >= 4
        assert (area(ring) > 0) == (i == 0)
total = sum(area(r) for p in polys for r in p)
assert abs(total - env['properties']['area']) < 1e-6 * total
kinds = {x['properties']['kind'] for x in f[1:]}
assert kinds == {'lead_point', 'wheel', 'body_corner', 'hitch'}, kinds
for x in f[1:]:
    assert x['geometry']['type'] == 'LineString' and len(x['geometry']['coordinates']) >= 2
    assert x['properties']['unit'] in (1, 2) and x['properties']['name']
std = sorted(x['properties']['standard'] for x in f if 'standard' in x['properties'])
assert std == ['front_overhang', 'inner_rear_wheel', 'outer_front_wheel'], std
lead = [x for x in f if x['properties']['kind'] == 'lead_point'][0]['geometry']['coordinates']
assert lead[0] == [0, -60] and abs(lead[-1][0] - 41) < 1e-9 and abs(lead[-1][1] - 41) < 1e-9, lead
)PY";
  CHECK(python(check, out) == 0);

  // Deterministic: a second run gives the same bytes.
  const auto again = tmp.path("again.geojson");
  REQUIRE(run(tmp, {"envelope", "--vehicle", table1, "--path", turn90, "-o", again}).code == 0);
  CHECK(slurp(out) == slurp(again));
}

TEST_CASE("cli.envelope.units_m_and_stdout") {
  TempDir tmp;
  const auto r = run(tmp, {"envelope", "--vehicle", table1, "--path", turn90, "--units", "m",
                           "--tolerance", "0.02"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("{\n  \"type\": \"FeatureCollection\",\n  \"units\": \"m\""));
  CHECK_THAT(r.out, Catch::Contains("\"kind\": \"envelope\""));
  CHECK_THAT(r.out, Catch::Contains("[0, -18.288]"));  // the lead point's start, in metres
}

TEST_CASE("cli.envelope.bad_input_exits_2_and_writes_nothing") {
  TempDir tmp;
  const auto v = tmp.write("v.toml", slurp(table1));
  const auto p = tmp.write("p.toml", slurp(turn90));
  const auto out = tmp.path("out.geojson");
  const auto r = run(tmp, {"envelope", "--vehicle", v, "--path", p, "-o", out, "--tolerance", "0"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("option '--tolerance'"));
  CHECK(tmp.entries() == 2);
  // An output that is an input: refused (by identity, or by name: a .toml is no GeoJSON).
  const auto over = run(tmp, {"envelope", "--vehicle", v, "--path", p, "-o", p});
  CHECK(over.code == 2);
  CHECK_THAT(over.err, Catch::Contains("refusing to overwrite input file") ||
                           Catch::Contains("envelope writes GeoJSON, not '.toml'"));
  CHECK(tmp.entries() == 2);
  // ... and by identity when its name is a GeoJSON one.
  const auto pg = tmp.write("p.geojson", slurp(turn90));
  const auto same = run(tmp, {"envelope", "--vehicle", v, "--path", pg, "-o", pg});
  CHECK(same.code == 2);
  CHECK_THAT(same.err, Catch::Contains("refusing to overwrite input file"));
  CHECK(tmp.entries() == 3);
  std::filesystem::remove(pg);
  const auto bad_path = tmp.write("bad.toml", "units = 'ft'\n");
  const auto b = run(tmp, {"envelope", "--vehicle", v, "--path", bad_path, "-o", out});
  CHECK(b.code == 2);
  CHECK_THAT(b.err, Catch::Contains("bad.toml"));
  CHECK(tmp.entries() == 3);
}
