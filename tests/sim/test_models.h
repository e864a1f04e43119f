// Small MJCF models shared by the simulation tests.
#ifndef PG_TESTS_SIM_TEST_MODELS_H_
#define PG_TESTS_SIM_TEST_MODELS_H_

#include <string>

namespace pg::test {

// A 1 kg slider on a prismatic x joint with a motor, and a position sensor.
inline std::string SliderXml(const std::string& integrator = "Euler",
                             double timestep = 0.001) {
  return R"(<mujoco model="slider">
  <option timestep=")" +
         std::to_string(timestep) + R"(" integrator=")" + integrator +
         R"(" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="cart">
      <joint name="x" type="slide" axis="1 0 0"/>
      <geom name="cart" type="box" size="0.1 0.1 0.1" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator><motor name="push" joint="x"/></actuator>
  <sensor><jointpos name="x_pos" joint="x"/></sensor>
</mujoco>)";
}

// A free-falling 0.1 kg sphere, no contacts.
inline std::string FallingBallXml(const std::string& integrator,
                                  double timestep) {
  return R"(<mujoco model="fall">
  <option timestep=")" +
         std::to_string(timestep) + R"(" integrator=")" + integrator +
         R"(" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="ball" pos="0 0 10">
      <freejoint name="ball"/>
      <geom type="sphere" size="0.05" mass="0.1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";
}

}  // namespace pg::test

#endif  // PG_TESTS_SIM_TEST_MODELS_H_
