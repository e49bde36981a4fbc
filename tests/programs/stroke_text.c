/* stroke_text: GLUT stroke fonts (Roman and MonoRoman), scaled and rotated,
   with glutStrokeLength used to centre a line (GLUT 3.7 API only). */
#include <GL/glut.h>
#include <GL/glu.h>

static float tilt = 0.0f;

static void centred(void *font, const char *text, float y, float scale)
{
    float w = (float)glutStrokeLength(font, (const unsigned char *)text);
    glPushMatrix();
    glTranslatef(-0.5f * w * scale, y, 0.0f);
    glScalef(scale, scale, scale);
    while (*text) glutStrokeCharacter(font, *text++);
    glPopMatrix();
}

static void display(void)
{
    const char *p;
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glLineWidth(2.0f);
    glColor3f(1.0f, 1.0f, 0.3f);
    centred(GLUT_STROKE_ROMAN, "Hello, GLUT!", 90.0f, 0.35f);
    glLineWidth(1.0f);
    glColor3f(0.5f, 0.9f, 1.0f);
    centred(GLUT_STROKE_MONO_ROMAN, "0123456789 mono", 30.0f, 0.2f);
    glColor3f(1.0f, 0.6f, 0.6f);
    glPushMatrix();
    glTranslatef(-170.0f, -50.0f, 0.0f);
    glRotatef(tilt, 0.0f, 0.0f, 1.0f);
    glScalef(0.15f, 0.15f, 0.15f);
    for (p = "The quick brown fox\njumps over the lazy dog."; *p; ++p)
        if (*p == '\n') {
            glPopMatrix();
            glPushMatrix();
            glTranslatef(-170.0f, -90.0f, 0.0f);
            glRotatef(tilt, 0.0f, 0.0f, 1.0f);
            glScalef(0.15f, 0.15f, 0.15f);
        } else {
            glutStrokeCharacter(GLUT_STROKE_ROMAN, *p);
        }
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    tilt += 2.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-w / 2.0, w / 2.0, -h / 2.0, h / 2.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(400, 300);
    glutCreateWindow("stroke_text");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
