/* trim: a trimmed NURBS surface. The patch (a bicubic hill through GLU) is
   cut by trimming loops in its (u, v) parameter space: the outer boundary
   (counter-clockwise, piecewise linear), a triangular hole (clockwise,
   piecewise linear) and a lens-shaped hole made of two cubic Bezier pieces
   (clockwise, a NURBS trimming curve). 't' toggles the trimming, 'o' the
   outline display mode, 'x' / 'y' turn the surface. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat ctlpoints[4][4][3];
static GLUnurbsObj *nurb;
static int trimming = 1;
static GLfloat displayMode = GLU_FILL;
static GLfloat rotX = 320.0f, rotY = 10.0f;

static void makeSurface(void)
{
    int u, v;
    for (u = 0; u < 4; u++) {
        for (v = 0; v < 4; v++) {
            ctlpoints[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctlpoints[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctlpoints[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 2.0f : -2.0f;
        }
    }
}

static void nurbsError(GLenum code)
{
    fprintf(stderr, "trim: NURBS error: %s\n", gluErrorString(code));
    exit(1);
}

static void init(void)
{
    GLfloat frontDiffuse[] = { 0.3f, 0.8f, 0.4f, 1.0f };
    GLfloat backDiffuse[] = { 0.8f, 0.4f, 0.3f, 1.0f };
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    GLfloat lightPos[] = { 1.0f, 2.0f, 3.0f, 0.0f };

    glClearColor(0.05f, 0.05f, 0.15f, 0.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, frontDiffuse);
    glMaterialfv(GL_BACK, GL_DIFFUSE, backDiffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);

    makeSurface();
    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 20.0f);
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, displayMode);
    gluNurbsCallback(nurb, GLU_ERROR, (void (*)(void))nurbsError);
}

static void trimLoops(void)
{
    /* outer boundary: the whole parameter square, counter-clockwise */
    GLfloat edge[5][2] = {
        { 0.0f, 0.0f }, { 1.0f, 0.0f }, { 1.0f, 1.0f }, { 0.0f, 1.0f }, { 0.0f, 0.0f }
    };
    /* a triangular hole, clockwise */
    GLfloat triangle[4][2] = {
        { 0.15f, 0.15f }, { 0.3f, 0.45f }, { 0.45f, 0.15f }, { 0.15f, 0.15f }
    };
    /* a lens-shaped hole: two cubic Bezier pieces sharing their ends, clockwise */
    GLfloat lens[7][2] = {
        { 0.5f, 0.7f }, { 0.55f, 0.9f }, { 0.75f, 0.9f }, { 0.8f, 0.7f },
        { 0.75f, 0.5f }, { 0.55f, 0.5f }, { 0.5f, 0.7f }
    };
    GLfloat lensKnots[11] = { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 2.0f, 2.0f, 2.0f, 2.0f };

    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 4, &triangle[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluNurbsCurve(nurb, 11, lensKnots, 2, &lens[0][0], 4, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
}

static void display(void)
{
    GLfloat knots[8] = { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotX, 1.0f, 0.0f, 0.0f);
    glRotatef(rotY, 0.0f, 0.0f, 1.0f);
    glScalef(0.5f, 0.5f, 0.5f);

    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0],
                    4, 4, GL_MAP2_VERTEX_3);
    if (trimming) trimLoops();
    gluEndSurface(nurb);

    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 2.0, 9.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 't': trimming = !trimming; break;
    case 'o':
        displayMode = displayMode == GLU_FILL ? GLU_OUTLINE_POLYGON : GLU_FILL;
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, displayMode);
        break;
    case 'x': rotX += 60.0f; break;
    case 'y': rotY += 45.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("trim");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
