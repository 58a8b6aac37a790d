// The reader on the six real LS-DYNA families of reference/d3plot (figures from their READMEs and
// an independent decode), including the two VTK 9.1 cannot read (EXTRA = 64) and IT != 0.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "solver/output/d3plot_reader.hpp"
#include "solver/output/element_shape.hpp"
#include "test_data.hpp"

namespace valsalva::output {
namespace {

/// The family's root file inside the shared folder (vendored in tests/data too, see its SOURCES.md).
std::string sample(const std::string& name) { return "reference/d3plot/" + name + "/d3plot"; }

double max_displacement(const D3plotStateData& d) {
  double m = 0.0;
  for (std::size_t i = 0; i + 2 < d.displacements.size(); i += 3)
    m = std::max(m, std::sqrt(double(d.displacements[i]) * d.displacements[i] + double(d.displacements[i + 1]) * d.displacements[i + 1] +
                              double(d.displacements[i + 2]) * d.displacements[i + 2]));
  return m;
}

struct Expected {
  const char* name;
  std::size_t nodes, solids, beams, shells, states, files;
  double t_last, max_u;
  std::int64_t state_words;
};

// README figures (max |u| at the last state computed by d3plot_raw.py / VTK in double precision).
const Expected kSamples[] = {
    {"ansys_solid_tets", 1065, 548, 0, 0, 22, 3, 1.0001614e-3, 91.6662963, 13983},
    {"ansys_solid_beam_extra64", 1940, 1512, 544, 0, 12, 3, 10.001174, 87.1240889, 83257},
    {"lasso_simple_d3plot_shells", 4915, 0, 0, 4696, 1, 2, 0.0, 0.0, 527937},
    {"lasso_beamip_beam", 2, 0, 1, 0, 2, 2, 1.7400739e-3, 1.6098202e-06, 47},
    {"lasso_node_temperature_shells", 2185, 0, 0, 2075, 23, 2, 20.0, 0.0, 8742},
    {"lasso_solid_int_extra64", 106, 16, 0, 16, 22, 23, 0.100000195, 15.7057947, 2983},
};

TEST(D3plotSamples, CountsTimesAndLastDisplacementMatchTheReadmes) {
  test_data::Files files;
  for (const Expected& e : kSamples) {
    SCOPED_TRACE(e.name);
    const std::string path = files(sample(e.name));
    if (path.empty()) continue;
    const D3plotReader r(path);
    const D3plotGeometry& g = r.geometry();
    EXPECT_EQ(g.node_count(), e.nodes);
    EXPECT_EQ(g.solid_count(), e.solids);
    EXPECT_EQ(g.beam_count(), e.beams);
    EXPECT_EQ(g.shell_count(), e.shells);
    EXPECT_EQ(r.files().size(), e.files);
    EXPECT_EQ(r.layout().state_words, e.state_words);
    ASSERT_EQ(r.state_count(), e.states);
    EXPECT_EQ(r.times().front(), 0.0);
    EXPECT_NEAR(r.times().back(), e.t_last, 1e-7 * std::max(1.0, e.t_last));
    for (std::size_t k = 1; k < r.times().size(); ++k) EXPECT_GT(r.times()[k], r.times()[k - 1]);
    const D3plotStateData last = r.read_state(r.state_count() - 1);
    if (e.max_u > 0) {
      EXPECT_NEAR(max_displacement(last), e.max_u, 1e-6 * e.max_u);
    }
    for (auto x : last.solid_deleted) EXPECT_EQ(x, 0);
    EXPECT_TRUE(r.warnings().empty()) << (r.warnings().empty() ? "" : r.warnings()[0]);
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

TEST(D3plotSamples, AnsysTetsAreDegenerateHexahedraWithADeletionTable) {
  VALSALVA_DATA_FILE(path, sample("ansys_solid_tets"));
  const D3plotReader r(path);
  EXPECT_EQ(r.layout().mdlopt, 2);
  EXPECT_EQ(r.control().release, "R100");
  std::size_t tets = 0;
  for (const auto& n : r.geometry().solid_nodes) tets += solid_cell(n).shape == CellShape::Tetrahedron;
  EXPECT_EQ(tets, 548u);
  EXPECT_EQ(r.states_in_file(1), 21u);
  EXPECT_EQ(r.states_in_file(2), 1u);
  const D3plotStateData first = r.read_state(0);
  EXPECT_FLOAT_EQ(first.globals[0], 227347.5625f);  // KE of the first state (d3plot_raw)
  EXPECT_FLOAT_EQ(first.globals[3], 344.7793884277344f);
}

TEST(D3plotSamples, AnsysBeamExtra64HasSolidStrainsAndBeamHistory) {
  VALSALVA_DATA_FILE(path, sample("ansys_solid_beam_extra64"));
  const D3plotReader r(path);
  const D3plotLayout& L = r.layout();
  EXPECT_EQ(L.extra, 64);
  EXPECT_EQ(L.istrn, 1);  // from NV2D = 45 although there are no shells
  EXPECT_EQ(L.nv1d, 81);
  EXPECT_EQ(r.control().at(kWordNeipb), 10);
  EXPECT_EQ(r.states_in_file(1), 11u);
  EXPECT_EQ(r.geometry().parts.size(), 2u);
  EXPECT_EQ(r.geometry().parts[1].title, "ball");
  const D3plotStateData d = r.read_state(5);
  EXPECT_EQ(d.solid_history_count, 0);
  EXPECT_EQ(d.solid_strain.size(), 6u * 1512);
  EXPECT_EQ(d.beam_values.size(), 81u * 544);
  EXPECT_FLOAT_EQ(r.read_state(0).globals[5], -9.802027702331543f);
}

TEST(D3plotSamples, LassoSolidIntHasEightGaussPointsFiveShellLayersAndMassScaling) {
  VALSALVA_DATA_FILE(path, sample("lasso_solid_int_extra64"));
  const D3plotReader r(path);
  const D3plotLayout& L = r.layout();
  EXPECT_EQ(L.solid.points, 8);
  EXPECT_EQ(L.shell.layers, 5);
  EXPECT_NE(L.node_block(D3plotNodeBlock::Kind::MassScaling), nullptr);  // IT = 10
  std::vector<std::int64_t> ids;
  for (const auto& p : r.geometry().parts) ids.push_back(p.id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{1000, 2000, 3000, 4000}));
  EXPECT_EQ(r.geometry().parts[2].title, "shell_mat_1");
  EXPECT_EQ(r.title(), "50 percent rund");
  const D3plotStateData d = r.read_state(21);
  EXPECT_EQ(d.solid_stress.size(), 16u * 8 * 6);
  EXPECT_EQ(d.shell_stress.size(), 16u * 5 * 6);
  EXPECT_EQ(d.shell_history.size(), 16u * 5);
  // The node ids have gaps (1..120 for 106 nodes) and stay ascending.
  EXPECT_EQ(r.geometry().node_ids.back(), 120);
}

TEST(D3plotSamples, LassoNodeTemperaturesWithoutCoordinates) {
  VALSALVA_DATA_FILE(path, sample("lasso_node_temperature_shells"));
  const D3plotReader r(path);
  EXPECT_EQ(r.control().at(kWordIt), 1);
  EXPECT_EQ(r.geometry().parts[0].id, 1000000);
  EXPECT_EQ(r.geometry().parts[0].title, "Profil_Shells");
  EXPECT_EQ(r.geometry().node_ids.front(), 100001);
  EXPECT_EQ(r.geometry().node_ids.back(), 102185);
  const D3plotStateData d = r.read_state(22);
  EXPECT_TRUE(d.coordinates.empty());
  EXPECT_EQ(d.temperatures.size(), 2185u);
  EXPECT_EQ(d.velocities.size(), 3u * 2185);
  EXPECT_TRUE(d.shell_stress.empty());  // NV2D = 0
  std::size_t triangles = 0;
  for (const auto& n : r.geometry().shell_nodes) triangles += shell_cell(n).shape == CellShape::Triangle;
  EXPECT_EQ(triangles, 12u);
  float tmax = 0;
  for (float t : d.temperatures) tmax = std::max(tmax, t);
  EXPECT_GT(tmax, 0.0f);
}

TEST(D3plotSamples, LassoShellsAndBeamRecords) {
  VALSALVA_DATA_FILE(shells, sample("lasso_simple_d3plot_shells"));
  VALSALVA_DATA_FILE(beam, sample("lasso_beamip_beam"));
  const D3plotReader r(shells);
  EXPECT_EQ(r.layout().nv2d, 102);
  EXPECT_EQ(r.layout().istrn, 1);
  EXPECT_EQ(r.geometry().parts[0].title, "Zugprobe");
  EXPECT_EQ(r.geometry().node_ids[2], 246);  // non-contiguous ids, README
  const D3plotStateData d = r.read_state(0);
  EXPECT_EQ(d.shell_history_count, 19);
  EXPECT_EQ(d.shell_strain.size(), 12u * 4696);
  EXPECT_EQ(d.shell_thickness.size(), 4696u);
  EXPECT_GT(d.shell_thickness[0], 0.0f);
  const D3plotReader b(beam);
  EXPECT_EQ(b.layout().nv1d, 26);
  EXPECT_EQ(b.geometry().parts[0].title, "SECTION_BEAM");
  EXPECT_TRUE(b.read_state(1).velocities.empty());
}

}  // namespace
}  // namespace valsalva::output
