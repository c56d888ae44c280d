package org.indoorar.scene.vrml.parse;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlWarning;
import org.junit.jupiter.api.Test;

class VrmlParserTest {

    private static VrmlScene parse(String body) throws VrmlException {
        return VrmlParser.parse("#VRML V2.0 utf8\n" + body, Path.of("t.wrl"));
    }

    private static String error(String body) {
        try {
            parse(body);
        } catch (VrmlException e) {
            return e.getMessage();
        }
        throw new AssertionError("no error for: " + body);
    }

    @Test
    void headerIsChecked() {
        assertThatThrownBy(() -> VrmlParser.parse("#VRML V1.0 ascii\n", Path.of("old.wrl")))
                .hasMessage("old.wrl:1:1: version 1.0 is not supported (only VRML97, '#VRML V2.0 utf8')");
        assertThatThrownBy(() -> VrmlParser.parse("Group {}\n", Path.of("x.wrl")))
                .hasMessageStartingWith("x.wrl:1:1: the first line must be the VRML97 header");
    }

    @Test
    void everyFieldTypeParses() throws VrmlException {
        VrmlScene s = parse("""
                # comment
                DEF T Transform { translation 1 -2.5e1 .5 rotation 0,1,0, 1.5707963 scale 2 2 2
                  children [ Shape {
                    appearance Appearance { texture PixelTexture { image 2 1 3 0xFF0000 0x00ff00 repeatS FALSE } }
                    geometry IndexedFaceSet { coordIndex [0 1 2 -1] creaseAngle 0.5 ccw FALSE
                      coord Coordinate { point [0 0 0, 1 0 0, 1 1 0] } } } ] }
                WorldInfo { info [ "a \\"quoted\\" word" "second" ] title "t" }
                TimeSensor { cycleInterval 2.5 loop TRUE }
                Switch { whichChoice -1 choice [] }
                Background { skyColor [ 0 0 1 ] skyAngle 1.2 }
                """);
        VrmlNode t = s.roots().get(0);
        assertThat(t.defName()).isEqualTo("T");
        assertThat(t.vec("translation")).containsExactly(1, -25, 0.5);
        assertThat(t.vec("rotation")).containsExactly(0, 1, 0, 1.5707963);
        VrmlNode shape = t.nodes("children").get(0);
        VrmlNode tex = shape.node("appearance").node("texture");
        assertThat((int[]) tex.get("image")).containsExactly(2, 1, 3, 0xFF0000, 0x00FF00);
        assertThat(tex.bool("repeatS", true)).isFalse();
        VrmlNode ifs = shape.node("geometry");
        assertThat(ifs.ints("coordIndex")).containsExactly(0, 1, 2, -1);
        assertThat(ifs.node("coord").doubles("point")).hasSize(9);
        assertThat(ifs.bool("ccw", true)).isFalse();
        assertThat(s.roots().get(1).strings("info")).containsExactly("a \"quoted\" word", "second");
        assertThat(s.roots().get(2).number("cycleInterval", 0)).isEqualTo(2.5);
        assertThat(s.roots().get(3).int32("whichChoice", 0)).isEqualTo(-1);
        assertThat(s.roots().get(4).doubles("skyAngle")).containsExactly(1.2);
    }

    @Test
    void useSharesTheNode() throws VrmlException {
        VrmlScene s = parse("""
                DEF A Appearance { material Material { diffuseColor 1 0 0 } }
                Shape { appearance USE A geometry Box {} }
                Shape { appearance USE A geometry Sphere {} }
                """);
        assertThat(s.roots().get(1).node("appearance")).isSameAs(s.roots().get(0))
                .isSameAs(s.roots().get(2).node("appearance"));
        assertThat(s.defs()).containsKey("A");
    }

    @Test
    void protoInstancesAreExpandedWithTheirValues() throws VrmlException {
        VrmlScene s = parse("""
                PROTO Colored [ field SFColor c 0 0 0 exposedField SFFloat r 1 eventIn SFBool go ] {
                  PROTO Inner [ field SFColor ic 1 1 1 ] { Material { diffuseColor IS ic } }
                  Shape { appearance Appearance { material Inner { ic IS c } } geometry Sphere { radius IS r } }
                  Group {}
                }
                DEF X Colored { c 0 1 0 }
                Colored { r 3 }
                """);
        VrmlNode x = s.roots().get(0);
        assertThat(x.typeName()).isEqualTo("Shape");
        assertThat(x.defName()).isEqualTo("X");
        assertThat(x.node("appearance").node("material").vec("diffuseColor")).containsExactly(0, 1, 0);
        assertThat(x.node("geometry").number("radius", 0)).isEqualTo(1);
        VrmlNode y = s.roots().get(1);
        assertThat(y.node("geometry").number("radius", 0)).isEqualTo(3);
        assertThat(y.node("appearance").node("material").vec("diffuseColor")).containsExactly(0, 0, 0);
        assertThat(y).isNotSameAs(x);
    }

    @Test
    void externProtoScriptAndRouteAreReported() throws VrmlException {
        VrmlScene s = parse("""
                EXTERNPROTO Far [ field SFFloat size ] "far.wrl#Far"
                DEF F Far { size 2 }
                DEF S Script { url "javascript: function f(){}" field SFInt32 n 3 eventIn SFBool go }
                DEF T TouchSensor {}
                ROUTE T.isActive TO S.go
                """);
        assertThat(s.routes()).hasSize(1);
        assertThat(s.routes().get(0).fromNode()).isEqualTo("T");
        assertThat(s.routes().get(0).toEvent()).isEqualTo("go");
        assertThat(s.warnings()).extracting(VrmlWarning::toString).anySatisfy(w -> assertThat(w)
                .startsWith("t.wrl:2:1: EXTERNPROTO Far is not loaded"));
        assertThat(s.warnings()).extracting(VrmlWarning::message).anySatisfy(w -> assertThat(w).startsWith("Script not run"))
                .anySatisfy(w -> assertThat(w).contains("1 ROUTE statement(s) kept but not executed"));
        assertThat(s.roots().get(0).typeName()).isEqualTo("Group");
        assertThat(s.roots().get(1).int32("n", 0)).isEqualTo(3);
    }

    @Test
    void errorsNameLineAndColumn() {
        assertThat(error("Shape {\n  geometry Box { size 1 2 }\n}")).isEqualTo(
                "t.wrl:3:27: expected a number for Box.size (3 numbers) but found '}'");
        assertThat(error("Transfrom { }")).isEqualTo("t.wrl:2:1: unknown node type 'Transfrom'");
        assertThat(error("Group { kids [] }")).isEqualTo("t.wrl:2:9: Group has no field 'kids'");
        assertThat(error("Shape { geometry USE Nope }")).isEqualTo(
                "t.wrl:2:22: USE Nope: no node DEF Nope before this point");
        assertThat(error("Group {\n children [ Shape {} \n")).startsWith("t.wrl:4:1: end of file in Group.children");
        assertThat(error("WorldInfo { title \"open")).isEqualTo("t.wrl:2:19: unterminated string");
        assertThat(error("Switch { whichChoice 1.5 }")).isEqualTo(
                "t.wrl:2:22: expected an integer for Switch.whichChoice but '1.5' is not a 32-bit integer");
        assertThat(error("IndexedFaceSet { set_coordIndex [ 0 1 2 ] }")).isEqualTo(
                "t.wrl:2:18: 'set_coordIndex' is an event of IndexedFaceSet, not a field: it cannot be given a value");
        assertThat(error("Material { diffuseColor IS c }")).isEqualTo(
                "t.wrl:2:12: diffuseColor IS c: IS is only allowed inside a PROTO body");
        assertThat(error("PROTO P [ field SFFloat a 1 ] { Sphere { radius IS b } }")).isEqualTo(
                "t.wrl:2:52: IS b: PROTO P declares no field or event 'b'");
        assertThat(error("Shape { } }")).isEqualTo("t.wrl:2:11: unexpected '}' at the top level");
        assertThat(error("Coordinate { point [ 0 0 0 1 ] }")).isEqualTo(
                "t.wrl:2:30: Coordinate.point: 4 numbers in the list opened at line 2, column 20, not a multiple of 3");
    }

    @Test
    void nodeCannotUseItselfAndNeverLoops() {
        // DEF names are bound after the node's body, so a node cannot contain itself.
        assertThat(error("DEF G Group { children [ USE G ] }")).contains("USE G: no node DEF G");
        // Garbage input ends with an error, not a hang.
        assertThat(error("{ [ ] }")).startsWith("t.wrl:2:1:");
        assertThat(error("DEF")).startsWith("t.wrl:2:4: expected a name after DEF");
    }

    @Test
    void mfNodeAcceptsASingleNodeAndDefUseInLists() throws VrmlException {
        VrmlScene s = parse("Group { children DEF B Shape { geometry Box {} } }\nGroup { children [ USE B USE B ] }");
        List<VrmlNode> kids = s.roots().get(1).nodes("children");
        assertThat(kids).hasSize(2);
        assertThat(kids.get(0)).isSameAs(kids.get(1)).isSameAs(s.roots().get(0).nodes("children").get(0));
    }

    @Test
    void aControlCharacterIsAnErrorNotAnEmptyName() {
        assertThat(error("DEF \u0001 Group {}")).isEqualTo("t.wrl:2:5: unexpected character U+0001");
        assertThat(error("Group { children [ \u007f ] }")).isEqualTo("t.wrl:2:20: unexpected character U+007F");
    }
}
