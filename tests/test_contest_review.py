

def test_a_stub_at_the_3pi_s_outer_sensor_is_no_box_edge():
    # The 3pi+ 2040's five sensors: a 19 mm line darkens the middle three, and the fork
    # stub the outer right one: "all but one end sensor", read as the stop box's entry
    # (the robot stopped 3 m short). A box edge darkens all five at some point.
    from linefollow_sim.robot.params import load_robot_params
    from linefollow_sim.track import load_maze
    from tests.conftest import run_builtin

    robot = load_robot_params(MAZES.parent / "robots" / "pololu-3pi-2040.toml")
    maze = load_maze(MAZES / "contest" / "contest_19mm.toml")
    result = run_builtin(maze, 0, robot, algorithm="follow")
    assert result.status == "ok", result.reason
    assert result.firmware["follow"]["box_edges"] == 2
