package org.indoorar.app.cli.db;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.indoorar.app.cli.CliProcess;
import org.indoorar.app.cli.CliRun;
import org.indoorar.app.cli.ExitCodes;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The database tools on a small building written here by hand: db, element show, inspect, route. */
class DbCliTest {

    @TempDir
    Path tmp;

    String db;
    Path campus;

    @BeforeEach
    void campus() throws IOException {
        db = "jdbc:h2:file:" + tmp.resolve("data/facility");
        campus = tmp.resolve("campus");
        Path r = Files.createDirectories(campus.resolve("recs"));
        Files.writeString(campus.resolve("campus.properties"), "name=Test campus\ncrs=EPSG:32188\nrecords=recs\n");
        Files.writeString(r.resolve("buildings.csv"), "building_id,name,levels,height_m\nB,Hall,1,4\n");
        Files.writeString(r.resolve("floors.csv"), "floor_id,building_id,level,name,elevation_m\nB-1,B,1,Ground,20\n");
        Files.writeString(r.resolve("elements.csv"), "element_id,kind,name,building_id,floor_id,attributes\n"
                + "ROOM_1,room,\"Room 1, the big one\",B,B-1,area_m2=30\nEXIT_A,exit,Exit A,B,B-1,\n");
        Files.writeString(r.resolve("rooms.csv"), "element_id,number,name,occupant,office_hours,status\n"
                + "ROOM_1,1,Office,Ada,Mon 9-10,busy\n");
        Files.writeString(r.resolve("nav_nodes.csv"), "node_id,e,n,h,floor_id,exit\n"
                + "a,1000,2000,20,B-1,false\nb,1030,2000,20,B-1,false\nx,1030,2040,20,B-1,true\nr,1000,2005,20,B-1,false\n");
        Files.writeString(r.resolve("nav_edges.csv"), "from_node,to_node,kind\na,b,corridor\nb,x,door\na,r,door\n");
        Files.writeString(r.resolve("destinations.csv"), "name,kind,node_id,element_id\nExit A,exit,x,EXIT_A\n"
                + "Room 1,room,r,ROOM_1\n");
    }

    @Test
    void initImportShowInspectRouteExport() throws IOException {
        CliRun init = CliRun.of("db", "init", "--db", db);
        assertThat(init.exitCode()).as(init.err()).isEqualTo(ExitCodes.OK);
        assertThat(init.out()).contains("created").contains("schema version 1");
        assertThat(CliRun.of("db", "init", "--db", db).out()).contains("exists already at schema version 1");

        CliRun imp = CliRun.of("db", "import", "--db", db, "--campus", campus.toString());
        assertThat(imp.exitCode()).as(imp.err()).isEqualTo(ExitCodes.OK);
        assertThat(imp.out()).contains("imported 14 records");

        CliRun note = CliRun.of("inspect", "note", "--db", db, "--element", "ROOM_1", "--text", "lights ok", "--inspector", "jdoe");
        assertThat(note.exitCode()).as(note.err()).isEqualTo(ExitCodes.OK);
        CliRun defect = CliRun.of("inspect", "defect", "--db", db, "--element", "ROOM_1", "--at", "1001.25,2003.5,21.75",
                "--severity", "medium", "--text", "cracked tile", "--author", "asmith");
        assertThat(defect.exitCode()).as(defect.err()).isEqualTo(ExitCodes.OK);

        CliRun show = CliRun.of("element", "show", "--db", db, "ROOM_1");
        assertThat(show.exitCode()).as(show.err()).isEqualTo(ExitCodes.OK);
        assertThat(show.out()).contains("element:  ROOM_1 (room, version 1)", "name:     Room 1, the big one",
                "area_m2 = 30", "occupant: Ada", "busy", "inspections: 1", "jdoe: lights ok", "defects: 1",
                "asmith [medium] at 1001.250,2003.500,21.750: cracked tile");

        // 1 m off the corridor a-b, 10 m from a: to the corridor (1), to b (20), to the exit (40)
        CliRun route = CliRun.of("route", "--db", db, "--from", "1010,2001,20", "--to-exit");
        assertThat(route.exitCode()).as(route.err()).isEqualTo(ExitCodes.OK);
        assertThat(route.out()).startsWith("route to Exit A: 61.00 m, 4 points (via b x)")
                .contains("1010.000,2001.000,20.000\n1010.000,2000.000,20.000\n1030.000,2000.000,20.000\n1030.000,2040.000,20.000");
        CliRun toRoom = CliRun.of("route", "--db", db, "--from", "1010,2001,20", "--to", "Room 1");
        assertThat(toRoom.out()).startsWith("route to Room 1: 16.00 m");

        Path out = tmp.resolve("export");
        CliRun export = CliRun.of("db", "export", "--db", db, "--out", out.toString());
        assertThat(export.exitCode()).as(export.err()).isEqualTo(ExitCodes.OK);
        assertThat(Files.readString(out.resolve("elements.csv")))
                .isEqualTo("element_id,kind,name,building_id,floor_id,attributes\r\n"
                        + "EXIT_A,exit,Exit A,B,B-1,\r\nROOM_1,room,\"Room 1, the big one\",B,B-1,area_m2=30\r\n");
        assertThat(out.resolve("instructions.csv")).hasContent("element_id,step,text");

        CliRun info = CliRun.of("db", "info", "--db", db);
        assertThat(info.out()).contains("schema:   version 1, up to date").containsPattern("inspections +1")
                .containsPattern("sites +1")
                .containsPattern("elements +2");
    }

    @Test
    void badInputExitsWithTwoAndSaysWhere() throws IOException {
        Path bad = tmp.resolve("elements.csv");
        Files.writeString(bad, "element_id,kind,name,building_id,floor_id,attributes\nR1,room,A,,,\nR2,rom,B,,,\n");
        CliRun imp = CliRun.of("db", "import", "--db", db, bad.toString());
        assertThat(imp.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(imp.err()).contains(bad + ":3:4: kind 'rom' is not one of room, corridor");
        // nothing imported: not even line 2
        assertThat(CliRun.of("element", "show", "--db", db, "R1").exitCode()).isEqualTo(ExitCodes.BAD_INPUT);

        CliRun unknown = CliRun.of("element", "show", "--db", db, "NOPE");
        assertThat(unknown.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(unknown.err()).contains("no element 'NOPE'");
        CliRun severity = CliRun.of("inspect", "defect", "--db", db, "--element", "R1", "--at", "1,2,3",
                "--severity", "awful", "--text", "x");
        assertThat(severity.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(severity.err()).contains("--severity");
        CliRun notADb = CliRun.of("db", "info", "--db", "jdbc:mysql://localhost/x");
        assertThat(notADb.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(notADb.err()).contains("not a database URL IndoorAR knows");
        CliRun noServer = CliRun.of("db", "info", "--db", "jdbc:postgresql://127.0.0.1:1/none?connectTimeout=2");
        assertThat(noServer.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(noServer.err()).contains("cannot open the database jdbc:postgresql://127.0.0.1:1/none");
        assertThat(CliRun.of("route", "--db", db, "--from", "1,2,3").exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
    }

    @Test
    void theDatabaseComesFromTheEnvironmentOrTheDataFolder() throws Exception {
        // INDOORAR_DB names the database when --db is not given
        CliRun viaEnv = CliProcess.run(tmp, Map.of("INDOORAR_DB", db), "db", "init");
        assertThat(viaEnv.exitCode()).as(viaEnv.err()).isEqualTo(ExitCodes.OK);
        assertThat(viaEnv.out()).contains(tmp.resolve("data/facility").toString());
        assertThat(tmp.resolve("data/facility.mv.db")).exists();
        // without either: the user's data folder
        Map<String, String> env = new java.util.HashMap<>();
        env.put("INDOORAR_DB", null);
        env.put("XDG_DATA_HOME", tmp.resolve("xdg").toString());
        CliRun byDefault = CliProcess.run(tmp, env, "db", "init");
        assertThat(byDefault.exitCode()).as(byDefault.err()).isEqualTo(ExitCodes.OK);
        assertThat(tmp.resolve("xdg/indoorar/facility.mv.db")).exists();
    }

    @Test
    void everyDatabaseToolHasHelp() {
        for (String[] tool : new String[][] {{"db"}, {"db", "init"}, {"db", "info"}, {"db", "migrate"}, {"db", "import"},
                {"db", "export"}, {"db", "server"}, {"element", "show"}, {"inspect", "note"}, {"inspect", "defect"},
                {"route"}}) {
            String[] args = java.util.Arrays.copyOf(tool, tool.length + 1);
            args[tool.length] = "--help";
            CliRun help = CliRun.of(args);
            assertThat(help.exitCode()).as(String.join(" ", tool)).isEqualTo(ExitCodes.OK);
            assertThat(help.out()).startsWith("Usage: indoorar " + String.join(" ", tool));
        }
    }
}
